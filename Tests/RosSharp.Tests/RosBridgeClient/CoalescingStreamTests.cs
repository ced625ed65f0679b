namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Internal;
using Xunit;

/// <summary>
/// The stream under the client's WebSocket holds small frames back; the socket's writer flushes it
/// outside the WebSocket's send lock while the WebSocket may write a frame of its own, so the
/// connection must still get one write at a time and every byte once, in order.
/// </summary>
[TestKind(Kind.Unit)]
public class CoalescingStreamTests
{
    [Fact]
    public async Task Writes_and_flushes_from_two_tasks_at_once_reach_the_connection_one_at_a_time_every_byte_once_in_order()
    {
        var connection = new OneWriterAtATime();
        using var stream = new CoalescingStream(connection);
        const int Frames = 600;
        var flushing = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        bool done = false;

        Task frames = Task.Run(async () =>
        {
            await flushing.Task;
            for (int i = 0; i < Frames; i++)
            {
                // As the WebSocket's own frames (a pong, say) come: some while the writer holds.
                stream.Holding = i % 3 != 0;
                await stream.WriteAsync(BitConverter.GetBytes(i));
            }

            stream.Holding = false;
            Volatile.Write(ref done, true);
        });
        Task flushes = Task.Run(async () =>
        {
            flushing.TrySetResult();
            while (!Volatile.Read(ref done))
            {
                await stream.FlushPendingAsync(CancellationToken.None);
                await Task.Yield();
            }
        });
        await Task.WhenAll(frames, flushes).WaitAsync(TimeSpan.FromSeconds(30));
        await stream.FlushPendingAsync(CancellationToken.None);

        Assert.Equal(0, connection.Overlaps);
        byte[] written = connection.Written.ToArray();
        Assert.Equal(Enumerable.Range(0, Frames), Enumerable.Range(0, written.Length / 4).Select(i => BitConverter.ToInt32(written, i * 4)));
    }

    [Fact]
    public async Task Held_writes_go_out_together_with_the_next_write_that_is_not_held()
    {
        var connection = new OneWriterAtATime();
        using var stream = new CoalescingStream(connection);

        stream.Holding = true;
        await stream.WriteAsync(new byte[] { 1 });
        await stream.WriteAsync(new byte[] { 2 });
        Assert.Empty(connection.Written);
        stream.Holding = false;
        await stream.WriteAsync(new byte[] { 3 });

        Assert.Equal(new byte[] { 1, 2, 3 }, connection.Written);
        Assert.Equal(1, stream.InnerWrites);
    }

    /// <summary>A connection that counts writes that overlap, and yields inside each so they would.</summary>
    private sealed class OneWriterAtATime : Stream
    {
        private int active;
        private int overlaps;

        public List<byte> Written { get; } = new();

        public int Overlaps => Volatile.Read(ref overlaps);

        public override bool CanRead => false;

        public override bool CanSeek => false;

        public override bool CanWrite => true;

        public override long Length => throw new NotSupportedException();

        public override long Position { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }

        public override async ValueTask WriteAsync(ReadOnlyMemory<byte> buffer, CancellationToken cancellationToken = default)
        {
            if (Interlocked.Increment(ref active) > 1)
            {
                Interlocked.Increment(ref overlaps);
            }

            // Read the bytes only after a pause, as a socket may: what is written must stay as it was.
            await Task.Delay(1);
            byte[] copy = buffer.ToArray();
            lock (Written)
            {
                Written.AddRange(copy);
            }

            Interlocked.Decrement(ref active);
        }

        public override void Write(byte[] buffer, int offset, int count) => throw new NotSupportedException();

        public override void Flush()
        {
        }

        public override int Read(byte[] buffer, int offset, int count) => throw new NotSupportedException();

        public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

        public override void SetLength(long value) => throw new NotSupportedException();
    }
}

namespace RosSharp.RosBridgeClient.Internal;

#if NET7_0_OR_GREATER
using System;
using System.IO;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// The connection's stream under <see cref="System.Net.WebSockets.ClientWebSocket"/>, which writes
/// each frame with one write of its own: while <see cref="Holding"/> is set, small writes are
/// copied into one buffer and go out together at the next write that is not held, or at
/// <see cref="FlushPendingAsync"/>. Reads pass straight through.
/// </summary>
/// <remarks>
/// The WebSocket serializes its writes, so writes never overlap one another; they may overlap
/// reads, which touch nothing here.
/// </remarks>
internal sealed class CoalescingStream : Stream
{
    /// <summary>The most bytes held back; a write that would pass it sends what is held first.</summary>
    internal const int Capacity = 64 * 1024;

    private readonly Stream inner;
    private readonly byte[] held = new byte[Capacity];
    private readonly SemaphoreSlim writing = new(1, 1);
    private int length;

    public CoalescingStream(Stream inner)
    {
        this.inner = inner;
    }

    /// <summary>Whether the next writes may wait for a later one (set by the one sender, around a send).</summary>
    public bool Holding { get; set; }

    /// <summary>How many writes went to the connection itself (tests see the batching in it).</summary>
    public int InnerWrites { get; private set; }

    public override bool CanRead => true;

    public override bool CanSeek => false;

    public override bool CanWrite => true;

    public override long Length => throw new NotSupportedException();

    public override long Position
    {
        get => throw new NotSupportedException();
        set => throw new NotSupportedException();
    }

    /// <summary>Writes what is held back, if anything.</summary>
    /// <remarks>
    /// The socket's writer calls this outside the WebSocket's own send lock, while the WebSocket
    /// may be writing a frame of its own (its keep-alive pong, a close), so every write here takes
    /// <see cref="writing"/>: the connection gets one write at a time and the held bytes are never
    /// copied into while they are being written.
    /// </remarks>
    public async ValueTask FlushPendingAsync(CancellationToken cancellationToken)
    {
        await writing.WaitAsync(cancellationToken).ConfigureAwait(false);
        try
        {
            await WriteHeldAsync(cancellationToken).ConfigureAwait(false);
        }
        finally
        {
            writing.Release();
        }
    }

    public override async ValueTask WriteAsync(ReadOnlyMemory<byte> buffer, CancellationToken cancellationToken = default)
    {
        await writing.WaitAsync(cancellationToken).ConfigureAwait(false);
        try
        {
            if (length + buffer.Length <= Capacity && (Holding || length > 0))
            {
                buffer.Span.CopyTo(held.AsSpan(length));
                length += buffer.Length;
                if (!Holding)
                {
                    await WriteHeldAsync(cancellationToken).ConfigureAwait(false);
                }

                return;
            }

            await WriteHeldAsync(cancellationToken).ConfigureAwait(false);
            InnerWrites++;
            await inner.WriteAsync(buffer, cancellationToken).ConfigureAwait(false);
        }
        finally
        {
            writing.Release();
        }
    }

    public override Task WriteAsync(byte[] buffer, int offset, int count, CancellationToken cancellationToken) =>
        WriteAsync(buffer.AsMemory(offset, count), cancellationToken).AsTask();

    public override void Write(byte[] buffer, int offset, int count) =>
        WriteAsync(buffer.AsMemory(offset, count)).AsTask().GetAwaiter().GetResult();

    // The WebSocket flushes after frames it writes itself (a close, a pong); held bytes go with them.
    public override Task FlushAsync(CancellationToken cancellationToken) =>
        Holding ? Task.CompletedTask : FlushPendingAsync(cancellationToken).AsTask();

    public override void Flush() => FlushAsync(CancellationToken.None).GetAwaiter().GetResult();

    public override ValueTask<int> ReadAsync(Memory<byte> buffer, CancellationToken cancellationToken = default) =>
        inner.ReadAsync(buffer, cancellationToken);

    public override Task<int> ReadAsync(byte[] buffer, int offset, int count, CancellationToken cancellationToken) =>
        inner.ReadAsync(buffer, offset, count, cancellationToken);

    public override int Read(byte[] buffer, int offset, int count) => inner.Read(buffer, offset, count);

    public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

    public override void SetLength(long value) => throw new NotSupportedException();

    /// <summary>Under <see cref="writing"/>: the held bytes go out in one write.</summary>
    private async ValueTask WriteHeldAsync(CancellationToken cancellationToken)
    {
        if (length > 0)
        {
            int count = length;
            length = 0;
            InnerWrites++;
            await inner.WriteAsync(held.AsMemory(0, count), cancellationToken).ConfigureAwait(false);
        }
    }

    protected override void Dispose(bool disposing)
    {
        if (disposing)
        {
            inner.Dispose();
        }

        base.Dispose(disposing);
    }
}
#endif

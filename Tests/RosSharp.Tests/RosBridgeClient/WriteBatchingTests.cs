namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Collections.Generic;
using System.Text;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>
/// The socket's writer tells a batching transport when more messages are queued behind the one it
/// sends, so small ones share a socket write; whatever is held goes out before the writer waits,
/// and before a message that was asked to be known as sent counts as sent.
/// </summary>
[TestKind(Kind.Unit)]
public class WriteBatchingTests
{
    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task The_writer_says_more_follow_for_all_but_the_last_queued_message_and_flushes_before_it_waits()
    {
        var transport = new RecordingTransport();
        var queue = new OutgoingQueue<Outgoing>(1024 * 1024);
        for (int i = 0; i < 5; i++)
        {
            Assert.True(queue.TryAdd(new Outgoing(Encoding.UTF8.GetBytes($"m{i}"), null, null)));
        }

        queue.Complete();
        await new OutgoingWriter(transport, new MicrosoftSerializer(), null, queue, new Announcements()).RunAsync(restore: false, CancellationToken.None).WaitAsync(Bound);

        Assert.Equal(new[] { "m0 more", "m1 more", "m2 more", "m3 more", "m4", "flush" }, transport.Log);
    }

    [Fact]
    public async Task A_message_tracked_as_sent_is_flushed_before_it_counts_as_sent()
    {
        var transport = new RecordingTransport();
        var queue = new OutgoingQueue<Outgoing>(1024 * 1024);
        // Continuations inline, so the log shows what had happened when it completed.
        var sent = new TaskCompletionSource<bool>();
        _ = sent.Task.ContinueWith(_ => transport.Log.Add("sent"), TaskContinuationOptions.ExecuteSynchronously);
        Assert.True(queue.TryAdd(new Outgoing(Encoding.UTF8.GetBytes("tracked"), sent, null)));
        Assert.True(queue.TryAdd(new Outgoing(Encoding.UTF8.GetBytes("after"), null, null)));

        queue.Complete();
        await new OutgoingWriter(transport, new MicrosoftSerializer(), null, queue, new Announcements()).RunAsync(restore: false, CancellationToken.None).WaitAsync(Bound);

        Assert.Equal(new[] { "tracked more", "flush", "sent", "after", "flush" }, transport.Log);
    }

    /// <summary>A transport that batches, and logs what the writer asked of it.</summary>
    private sealed class RecordingTransport : IProtocol, IBatchingSender
    {
        public List<string> Log { get; } = new();

        public Uri Uri { get; } = new("ws://127.0.0.1:9/");

        public bool IsAlive => true;

        public Task ConnectAsync(CancellationToken cancellationToken) => Task.CompletedTask;

        public Task SendAsync(ReadOnlyMemory<byte> utf8Text, CancellationToken cancellationToken) => SendAsync(utf8Text, false, cancellationToken);

        public Task SendAsync(ReadOnlyMemory<byte> utf8Text, bool more, CancellationToken cancellationToken)
        {
            Log.Add(Encoding.UTF8.GetString(utf8Text.Span) + (more ? " more" : ""));
            return Task.CompletedTask;
        }

        public Task FlushAsync(CancellationToken cancellationToken)
        {
            Log.Add("flush");
            return Task.CompletedTask;
        }

        public Task<byte[]?> ReceiveAsync(CancellationToken cancellationToken) => Task.FromResult<byte[]?>(null);

        public Task CloseAsync(CancellationToken cancellationToken) => Task.CompletedTask;

        public ValueTask DisposeAsync() => default;
    }
}

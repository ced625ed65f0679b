namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Buffers;
using System.Net.WebSockets;
using System.Text;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// A plain WebSocket subscriber that only counts the messages it receives (the measuring
/// method of Benchmarks/README.md): it parses nothing, so every throughput row measures its publisher and what lies
/// between, not a client's decoding. A message whose first bytes hold <see cref="ProbeMark"/>
/// is a probe (<see cref="SubscriptionProbe"/>) and not counted; with a required mark, neither is
/// one without it (through the raw forwarder, the publisher's own <c>advertise</c>).
/// </summary>
public sealed class CountingSubscriber : IAsyncDisposable
{
    /// <summary>The text that marks a probe; no benchmark payload contains it (strings of <c>x</c>, base64 of the pixels).</summary>
    public const string ProbeMark = "probe";

    private static readonly byte[] Mark = Encoding.ASCII.GetBytes(ProbeMark);
    private readonly ClientWebSocket socket = new();
    private readonly byte[]? required;
    private readonly TaskCompletionSource<bool> probed = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private Task reading = Task.CompletedTask;
    private volatile ArrivalCounter? counter;

    /// <summary>Completes when the first probe has arrived: the subscription is in place.</summary>
    public Task Probed => probed.Task;

    private CountingSubscriber(string? requiredMark)
    {
        required = requiredMark is null ? null : Encoding.ASCII.GetBytes(requiredMark);
    }

    /// <summary>
    /// Connects to <paramref name="uri"/> and, for a bridge, sends <paramref name="subscribe"/> (a
    /// rosbridge <c>subscribe</c> operation); counts only messages whose first bytes hold <paramref name="requiredMark"/>, if given.
    /// </summary>
    public static async Task<CountingSubscriber> ConnectAsync(Uri uri, string? subscribe, string? requiredMark = null)
    {
        var subscriber = new CountingSubscriber(requiredMark);
        await subscriber.socket.ConnectAsync(uri, CancellationToken.None).ConfigureAwait(false);
        if (subscribe is not null)
        {
            await subscriber.socket.SendAsync(Encoding.UTF8.GetBytes(subscribe), WebSocketMessageType.Text, true, CancellationToken.None).ConfigureAwait(false);
        }

        subscriber.reading = Task.Run(subscriber.ReadAsync);
        return subscriber;
    }

    /// <summary>The rosbridge <c>subscribe</c> of <paramref name="topic"/>.</summary>
    public static string Subscribe(string topic, string type, string compression = "none") =>
        $"{{\"op\":\"subscribe\",\"id\":\"bench\",\"topic\":\"{topic}\",\"type\":\"{type}\",\"compression\":\"{compression}\"}}";

    /// <summary>Counts the next run's messages with <paramref name="next"/>.</summary>
    public void CountWith(ArrivalCounter next) => counter = next;

    public async ValueTask DisposeAsync()
    {
        socket.Abort();
        await reading.ContinueWith(t => t.Exception, TaskScheduler.Default).ConfigureAwait(false);
        socket.Dispose();
    }

    private async Task ReadAsync()
    {
        byte[] buffer = ArrayPool<byte>.Shared.Rent(256 * 1024);
        try
        {
            bool first = true;
            bool probe = false;
            bool counted = true;
            while (true)
            {
                ValueWebSocketReceiveResult result = await socket.ReceiveAsync(buffer.AsMemory(), CancellationToken.None).ConfigureAwait(false);
                if (result.MessageType == WebSocketMessageType.Close)
                {
                    return;
                }

                if (first)
                {
                    ReadOnlySpan<byte> start = buffer.AsSpan(0, Math.Min(result.Count, 512));
                    probe = start.IndexOf(Mark) >= 0;
                    counted = required is null || start.IndexOf(required) >= 0;
                }

                first = result.EndOfMessage;
                if (!result.EndOfMessage)
                {
                    continue;
                }

                if (probe)
                {
                    probed.TrySetResult(true);
                }
                else if (counted)
                {
                    counter?.Arrive();
                }
            }
        }
        finally
        {
            ArrayPool<byte>.Shared.Return(buffer);
        }
    }
}

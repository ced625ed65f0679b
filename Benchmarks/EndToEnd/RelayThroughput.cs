namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Net.WebSockets;
using System.Threading;
using System.Threading.Tasks;

/// <summary>Raw <see cref="ClientWebSocket"/> sender in a plain loop, through the <see cref="FrameForwarder"/>, to a <see cref="CountingSubscriber"/>.</summary>
public static class RelayThroughput
{
    /// <summary>Messages per second of <paramref name="bytes"/>-byte text frames.</summary>
    public static async Task<LoopResult> RunAsync(int bytes, int warmup, int count)
    {
        await using FrameForwarder forwarder = await FrameForwarder.StartAsync();
        await using CountingSubscriber receiver = await CountingSubscriber.ConnectAsync(new Uri(forwarder.Uri, "/sub"), subscribe: null);
        using var sender = new ClientWebSocket();
        await sender.ConnectAsync(new Uri(forwarder.Uri, "/pub"), CancellationToken.None);
        var payload = new byte[bytes];
        payload.AsSpan().Fill((byte)'x');
        LoopResult result = await PublishLoop.RunAsync(receiver.CountWith, warmup, count, async total =>
        {
            for (int i = 0; i < total; i++)
            {
                await sender.SendAsync(payload.AsMemory(), WebSocketMessageType.Text, true, CancellationToken.None);
            }

            return total;
        });
        // The measurement is over: abort rather than handshake.
        sender.Abort();
        return result;
    }
}

namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Net.WebSockets;
using System.Threading;
using System.Threading.Tasks;

/// <summary>Raw <see cref="ClientWebSocket"/> sender and receiver through the <see cref="FrameForwarder"/>.</summary>
public static class RelayThroughput
{
    /// <summary>Messages per second of <paramref name="bytes"/>-byte text frames.</summary>
    public static async Task<double> MessagesPerSecondAsync(int bytes, int warmup, int count, int window)
    {
        await using FrameForwarder forwarder = await FrameForwarder.StartAsync();
        using var receiver = new ClientWebSocket();
        await receiver.ConnectAsync(new Uri(forwarder.Uri, "/sub"), CancellationToken.None);
        using var sender = new ClientWebSocket();
        await sender.ConnectAsync(new Uri(forwarder.Uri, "/pub"), CancellationToken.None);

        var meter = new FlowMeter();
        Task reading = ReadAsync(receiver, meter);
        var payload = new byte[bytes];
        payload.AsSpan().Fill((byte)'x');
        double rate = await meter.RatePerSecondAsync(
            warmup,
            count,
            window,
            () => sender.SendAsync(payload.AsMemory(), WebSocketMessageType.Text, true, CancellationToken.None).AsTask(),
            Workload.Timeout);
        // The measurement is over: abort rather than handshake, and let the reader end with the socket.
        sender.Abort();
        receiver.Abort();
        await reading.ContinueWith(t => t.Exception, TaskScheduler.Default);
        return rate;
    }

    private static async Task ReadAsync(ClientWebSocket socket, FlowMeter meter)
    {
        var buffer = new byte[256 * 1024];
        while (true)
        {
            ValueWebSocketReceiveResult result = await socket.ReceiveAsync(buffer.AsMemory(), CancellationToken.None);
            if (result.MessageType == WebSocketMessageType.Close)
            {
                return;
            }

            if (result.EndOfMessage)
            {
                meter.Received();
            }
        }
    }
}

namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Net.WebSockets;
using System.Text;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// Publishes a probe on its own connection until the subscriber has one, so no counted message
/// goes out before the subscription is in place on the bridge, whichever client publishes them.
/// </summary>
public static class SubscriptionProbe
{
    /// <summary>Probes <paramref name="topic"/> with <paramref name="probe"/> (a <c>msg</c> holding <see cref="CountingSubscriber.ProbeMark"/>) until <paramref name="subscriber"/> has one.</summary>
    public static async Task UntilSubscribedAsync(Uri bridge, CountingSubscriber subscriber, string topic, string type, string probe)
    {
        using ClientWebSocket socket = await OpenUntilAsync(new Uri(bridge, "/probe"), subscriber.Probed, topic, type, probe).ConfigureAwait(false);
        socket.Abort();
    }

    /// <summary>
    /// Connects to <paramref name="uri"/>, advertises <paramref name="topic"/> and publishes
    /// <paramref name="probe"/> until <paramref name="probed"/> completes; returns the connection
    /// still open. On the real rosbridge, whose ROS publisher of a topic is shared by every client
    /// advertising it, closing it only after the publisher has advertised keeps that ROS publisher
    /// (and the ROS subscription connected to it) in place.
    /// </summary>
    public static async Task<ClientWebSocket> OpenUntilAsync(Uri uri, Task probed, string topic, string type, string probe)
    {
        var socket = new ClientWebSocket();
        try
        {
            using var limit = new CancellationTokenSource(TimeSpan.FromSeconds(20));
            await socket.ConnectAsync(uri, limit.Token).ConfigureAwait(false);
            await SendAsync(socket, $"{{\"op\":\"advertise\",\"topic\":\"{topic}\",\"type\":\"{type}\"}}", limit.Token).ConfigureAwait(false);
            string publish = $"{{\"op\":\"publish\",\"topic\":\"{topic}\",\"msg\":{probe}}}";
            while (!probed.IsCompleted)
            {
                await SendAsync(socket, publish, limit.Token).ConfigureAwait(false);
                await Task.WhenAny(probed, Task.Delay(20, limit.Token)).ConfigureAwait(false);
            }

            return socket;
        }
        catch
        {
            socket.Dispose();
            throw;
        }
    }

    private static Task SendAsync(ClientWebSocket socket, string text, CancellationToken token) =>
        socket.SendAsync(Encoding.UTF8.GetBytes(text), WebSocketMessageType.Text, true, token);
}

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
        using var socket = new ClientWebSocket();
        using var limit = new CancellationTokenSource(TimeSpan.FromSeconds(20));
        await socket.ConnectAsync(new Uri(bridge, "/probe"), limit.Token).ConfigureAwait(false);
        await SendAsync(socket, $"{{\"op\":\"advertise\",\"topic\":\"{topic}\",\"type\":\"{type}\"}}", limit.Token).ConfigureAwait(false);
        string publish = $"{{\"op\":\"publish\",\"topic\":\"{topic}\",\"msg\":{probe}}}";
        while (!subscriber.Probed.IsCompleted)
        {
            await SendAsync(socket, publish, limit.Token).ConfigureAwait(false);
            await Task.WhenAny(subscriber.Probed, Task.Delay(20, limit.Token)).ConfigureAwait(false);
        }

        socket.Abort();
    }

    private static Task SendAsync(ClientWebSocket socket, string text, CancellationToken token) =>
        socket.SendAsync(Encoding.UTF8.GetBytes(text), WebSocketMessageType.Text, true, token);
}

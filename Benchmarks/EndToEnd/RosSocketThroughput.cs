namespace RosSharp.Benchmarks.EndToEnd;

extern alias ros2;

using System;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.RosBridgeClient.Serializers;
using Ros2Image = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using Ros2String = ros2::RosSharp.RosBridgeClient.MessageTypes.Std.String;

/// <summary>Publisher → our bridge → subscriber, each a <see cref="RosSocket"/> on its own connection.</summary>
public static class RosSocketThroughput
{
    /// <summary>Messages per second of a <c>std_msgs/String</c> whose data is <paramref name="bytes"/> characters.</summary>
    public static Task<double> StringsPerSecondAsync(ISerializer serializer, int bytes, int warmup, int count, int window, bool clientOnly = false) =>
        RateAsync(serializer, new Ros2String { data = new string('x', bytes) }, warmup, count, window, clientOnly, "none");

    /// <summary>Messages per second of a <c>sensor_msgs/Image</c> with <paramref name="bytes"/> of pixel data, subscribed with <paramref name="compression"/>.</summary>
    public static Task<double> ImagesPerSecondAsync(ISerializer serializer, int bytes, int warmup, int count, int window, bool clientOnly = false, string compression = "none") =>
        RateAsync(serializer, Micro.SamplePayloads.Image(bytes), warmup, count, window, clientOnly, compression);

    /// <summary>Connects a socket to <paramref name="uri"/> with <paramref name="serializer"/>.</summary>
    public static async Task<RosSocket> ConnectAsync(Uri uri, ISerializer serializer)
    {
        var socket = new RosSocket(new WebSocketNetProtocol(uri), RosSocketOptions.Default with { Serializer = serializer });
        await socket.ConnectAsync();
        return socket;
    }

    /// <param name="clientOnly">
    /// Through the <see cref="FrameForwarder"/> instead of the bridge: what the two sockets cost
    /// without the bridge's parse and re-serialization, to tell the two apart.
    /// </param>
    /// <param name="compression">The subscriber's <c>compression</c>; the publisher always sends JSON, as to a real bridge.</param>
    private static async Task<double> RateAsync<T>(ISerializer serializer, T message, int warmup, int count, int window, bool clientOnly, string compression)
        where T : Message
    {
        await using RosBridgeServer? bridge = clientOnly ? null : await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        await using FrameForwarder? forwarder = clientOnly ? await FrameForwarder.StartAsync() : null;
        Uri uri = bridge?.Uri ?? forwarder!.Uri;
        await using RosSocket subscriber = await ConnectAsync(new Uri(uri, "/sub"), serializer);
        await using RosSocket publisher = await ConnectAsync(new Uri(uri, "/pub"), serializer);
        const string topic = "/bench";
        var meter = new FlowMeter();
        subscriber.Subscribe<T>(topic, _ => meter.Received(), compression: compression);
        string id = publisher.Advertise<T>(topic);
        if (bridge is not null)
        {
            // The forwarder answers no calls; through it the subscription is local and needs no wait.
            await subscriber.PingAsync();
            await publisher.PingAsync();
        }

        return await meter.RatePerSecondAsync(
            warmup,
            count,
            window,
            () =>
            {
                publisher.Publish(id, message);
                return Task.CompletedTask;
            },
            Workload.Timeout);
    }
}

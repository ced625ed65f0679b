namespace RosSharp.Benchmarks.EndToEnd;

extern alias ros2;

using System;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.RosBridgeClient.Serializers;
using Ros2Image = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using Ros2String = ros2::RosSharp.RosBridgeClient.MessageTypes.Std.String;

/// <summary>A <see cref="RosSocket"/> publisher's plain <c>Publish</c> loop → our bridge → a <see cref="CountingSubscriber"/>.</summary>
public static class RosSocketThroughput
{
    // Through the bridge or the forwarder, publishes (and not the advertise before them) carry
    // this, ours and roslibjs's alike (compact JSON, op first).
    internal const string PublishMark = "\"op\":\"publish\"";

    /// <summary>A <c>std_msgs/String</c> whose data is <paramref name="bytes"/> characters.</summary>
    public static Task<LoopResult> StringsAsync(ISerializer serializer, int bytes, int warmup, int count, bool clientOnly = false) =>
        RunAsync(serializer, new Ros2String { data = new string('x', bytes) }, BenchTopic.Strings, warmup, count, clientOnly);

    /// <summary>A <c>sensor_msgs/Image</c> with <paramref name="bytes"/> of pixel data.</summary>
    public static Task<LoopResult> ImagesAsync(ISerializer serializer, int bytes, int warmup, int count, bool clientOnly = false) =>
        RunAsync(serializer, Micro.SamplePayloads.Image(bytes), BenchTopic.Images, warmup, count, clientOnly);

    /// <summary>
    /// The same loop of images, received by a <see cref="RosSocket"/> subscriber asking for
    /// <paramref name="compression"/>, which decodes every message (the compression row).
    /// </summary>
    public static async Task<LoopResult> ImagesToSocketAsync(ISerializer serializer, int bytes, int warmup, int count, string compression)
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        await using RosSocket subscriber = await ConnectAsync(new Uri(bridge.Uri, "/sub"), serializer);
        await using RosSocket publisher = await ConnectAsync(new Uri(bridge.Uri, "/pub"), serializer);
        ArrivalCounter? counter = null;
        subscriber.Subscribe<Ros2Image>(BenchTopic.Images.Name, _ => counter?.Arrive(), compression: compression);
        await subscriber.PingAsync();
        string id = publisher.Advertise<Ros2Image>(BenchTopic.Images.Name);
        await publisher.PingAsync();
        LoopResult result = await PublishLoop.RunAsync(next => counter = next, warmup, count, PlainLoop(publisher, id, Micro.SamplePayloads.Image(bytes)));
        return result with { DroppedByBridge = DroppedBy(bridge), DroppedByClient = publisher.DroppedPublishes };
    }

    /// <summary>Connects a socket to <paramref name="uri"/> with <paramref name="serializer"/>.</summary>
    public static async Task<RosSocket> ConnectAsync(Uri uri, ISerializer serializer)
    {
        var socket = new RosSocket(new WebSocketNetProtocol(uri), RosSocketOptions.Default with { Serializer = serializer });
        await socket.ConnectAsync();
        return socket;
    }

    /// <param name="clientOnly">
    /// Through the <see cref="FrameForwarder"/> instead of the bridge: what the publishing socket
    /// costs without the bridge's parse and checks, to tell the two apart.
    /// </param>
    private static async Task<LoopResult> RunAsync<T>(ISerializer serializer, T message, BenchTopic topic, int warmup, int count, bool clientOnly)
        where T : Message
    {
        await using RosBridgeServer? bridge = clientOnly ? null : await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        await using FrameForwarder? forwarder = clientOnly ? await FrameForwarder.StartAsync() : null;
        Uri uri = bridge?.Uri ?? forwarder!.Uri;
        await using CountingSubscriber subscriber = await CountingSubscriber.ConnectAsync(
            new Uri(uri, "/sub"), clientOnly ? null : CountingSubscriber.Subscribe(topic.Name, topic.Type), PublishMark);
        if (bridge is not null)
        {
            await SubscriptionProbe.UntilSubscribedAsync(bridge.Uri, subscriber, topic.Name, topic.Type, topic.Probe);
        }

        await using RosSocket publisher = await ConnectAsync(new Uri(uri, "/pub"), serializer);
        string id = publisher.Advertise<T>(topic.Name);
        LoopResult result = await PublishLoop.RunAsync(subscriber.CountWith, warmup, count, PlainLoop(publisher, id, message));
        return result with { DroppedByBridge = bridge is null ? 0 : DroppedBy(bridge), DroppedByClient = publisher.DroppedPublishes };
    }

    /// <summary>What the bridge dropped for lagging clients, all its connections together.</summary>
    public static long DroppedBy(RosBridgeServer bridge) => bridge.GetConnectionStatistics().Sum(c => c.DroppedMessages);

    /// <summary>What a user writes: <c>Publish</c> in a loop, which waits only when the socket's outgoing queue is full.</summary>
    internal static Func<int, Task<int>> PlainLoop(RosSocket publisher, string id, Message message) => total =>
    {
        for (int i = 0; i < total; i++)
        {
            publisher.Publish(id, message);
        }

        // Dropped ones were sent in the user's eyes; they count as lost below.
        return Task.FromResult(total);
    };
}

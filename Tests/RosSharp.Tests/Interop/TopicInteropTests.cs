namespace RosSharp.Tests.Interop;

extern alias ros2;

using System;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Bridge;
using Xunit;
using Ros1Image = RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using Ros2Image = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using Ros2String = ros2::RosSharp.RosBridgeClient.MessageTypes.Std.String;

// Topics both ways between roslibjs's Topic and our RosSocket, through the embedded bridge:
// non-ASCII text, and a 1 MiB uint8[] (an image's data), which roslibjs sees as base64 text.
[Collection(InteropCollection.Name)]
[TestKind(Kind.Interop)]
public class TopicInteropTests
{
    private const string Ros1ImageType = "sensor_msgs/Image";
    private const string Ros2ImageType = "sensor_msgs/msg/Image";
    private static readonly TimeSpan Limit = NodePeer.Limit;

    [Theory]
    [InlineData("std_msgs/String")]
    [InlineData("std_msgs/msg/String")]
    public async Task Non_ascii_text_published_by_roslibjs_arrives_here_unchanged(string type)
    {
        await using var run = await InteropSession.StartAsync("chatter");
        string topic = run.Name;
        RosSocket socket = await run.ConnectAsync();
        var inbox = new Inbox<string>();
        socket.Subscribe<Ros2String>(topic, type, message => inbox.Add(message.data));
        await socket.PingAsync();

        NodePeer publisher = await run.StartPeerAsync("topic-publisher.mjs", "--topic", topic, "--type", type, "--text", Payloads.Text);
        JsonElement published = await publisher.EndsWithAsync("published");

        Assert.Equal(Payloads.Text, published.Str("data"));
        Assert.Equal(Payloads.Text, await inbox.NextAsync(Limit));
        run.AssertBridgeLoggedNoErrors();
    }

    [Theory]
    [InlineData("std_msgs/String")]
    [InlineData("std_msgs/msg/String")]
    public async Task Non_ascii_text_we_publish_reaches_roslibjs_unchanged(string type)
    {
        await using var run = await InteropSession.StartAsync("chatter");
        string topic = run.Name;
        NodePeer subscriber = await run.StartReadyPeerAsync("topic-subscriber.mjs", "--topic", topic, "--type", type);
        RosSocket socket = await run.ConnectAsync();

        string id = socket.Advertise(topic, type);
        await socket.PublishAsync(id, new Ros2String { data = Payloads.Text });

        Assert.Equal(Payloads.Text, (await subscriber.EndsWithAsync("message")).Str("data"));
        run.AssertBridgeLoggedNoErrors();
    }

    [Theory]
    [InlineData(Ros1ImageType, "base64")]
    [InlineData(Ros2ImageType, "base64")]
    [InlineData(Ros2ImageType, "array")]
    public async Task A_1_MiB_image_published_by_roslibjs_arrives_here_intact(string type, string dataForm)
    {
        await using var run = await InteropSession.StartAsync("camera");
        string topic = run.Name;
        RosSocket socket = await run.ConnectAsync();
        var inbox = new Inbox<ReceivedImage>();
        if (type == Ros1ImageType)
        {
            socket.Subscribe<Ros1Image>(topic, m => inbox.Add(new ReceivedImage(m.width, m.height, m.encoding, m.step, m.header.frame_id, m.header.stamp.secs, m.data)));
        }
        else
        {
            socket.Subscribe<Ros2Image>(topic, m => inbox.Add(new ReceivedImage(m.width, m.height, m.encoding, m.step, m.header.frame_id, (uint)m.header.stamp.sec, m.data)));
        }

        await socket.PingAsync();

        string side = Payloads.ImageSide.ToString(System.Globalization.CultureInfo.InvariantCulture);
        NodePeer publisher = await run.StartPeerAsync(
            "topic-publisher.mjs", "--topic", topic, "--type", type, "--width", side, "--height", side, "--data-form", dataForm, "--frame-id", Payloads.FrameId);
        JsonElement published = await publisher.EndsWithAsync("published");
        ReceivedImage image = await inbox.NextAsync(Limit);

        byte[] expected = Payloads.PatternBytes(Payloads.ImageSide * Payloads.ImageSide);
        Assert.Equal(Payloads.Sha256(expected), published.Str("data_sha256"));
        Assert.Equal(((uint)Payloads.ImageSide, (uint)Payloads.ImageSide, "mono8", (uint)Payloads.ImageSide), (image.Width, image.Height, image.Encoding, image.Step));
        Assert.Equal(Payloads.FrameId, image.FrameId);
        Assert.Equal(1_700_000_000u, image.StampSeconds);
        Assert.Equal(expected.Length, image.Data.Length);
        Assert.Equal(Payloads.Sha256(expected), Payloads.Sha256(image.Data));
        run.AssertBridgeLoggedNoErrors();
    }

    [Theory]
    [InlineData(Ros1ImageType)]
    [InlineData(Ros2ImageType)]
    public async Task A_1_MiB_image_we_publish_reaches_roslibjs_as_base64_intact(string type)
    {
        await using var run = await InteropSession.StartAsync("camera");
        string topic = run.Name;
        NodePeer subscriber = await run.StartReadyPeerAsync("topic-subscriber.mjs", "--topic", topic, "--type", type, "--image", "1");
        RosSocket socket = await run.ConnectAsync();
        byte[] data = Payloads.PatternBytes(Payloads.ImageSide * Payloads.ImageSide);
        const uint side = Payloads.ImageSide;
        Message image = type == Ros1ImageType
            ? new Ros1Image { width = side, height = side, encoding = "mono8", step = side, data = data, header = { frame_id = Payloads.FrameId, seq = 3, stamp = { secs = 1_700_000_000 } } }
            : new Ros2Image { width = side, height = side, encoding = "mono8", step = side, data = data, header = { frame_id = Payloads.FrameId, stamp = { sec = 1_700_000_000 } } };

        string id = socket.Advertise(topic, type);
        await socket.PublishAsync(id, image);
        JsonElement received = await subscriber.EndsWithAsync("message");

        Assert.Equal("base64", received.Str("data_form"));
        Assert.Equal(data.Length, received.At("data_bytes").GetInt32());
        Assert.Equal(Payloads.Sha256(data), received.Str("data_sha256"));
        Assert.Equal(Payloads.ImageSide, received.At("width").GetInt32());
        Assert.Equal(Payloads.ImageSide, received.At("step").GetInt32());
        Assert.Equal("mono8", received.Str("encoding"));
        Assert.Equal(Payloads.FrameId, received.At("header").Str("frame_id"));
        Assert.Equal(1_700_000_000, received.At("header", "stamp", type == Ros1ImageType ? "secs" : "sec").GetInt32());
        run.AssertBridgeLoggedNoErrors();
    }

    private sealed record ReceivedImage(uint Width, uint Height, string Encoding, uint Step, string FrameId, uint StampSeconds, byte[] Data);
}

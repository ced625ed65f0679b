namespace RosSharp.Tests.Interop;

extern alias ros2;

using System;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Bridge;
using Xunit;
using Ros1Image = RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using Ros2Image = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using Ros2String = ros2::RosSharp.RosBridgeClient.MessageTypes.Std.String;

// roslibjs's Topic subscribing with compression through the embedded bridge: its own decoders
// (cbor2 for the binary CBOR frames, fast-png for op png) must read what our bridge sends as
// the same messages it gets without compression.
[Collection(InteropCollection.Name)]
[TestKind(Kind.Interop)]
public class CompressionInteropTests
{
    private static readonly TimeSpan Limit = NodePeer.Limit;

    [Theory]
    [InlineData("std_msgs/String", "none")]
    [InlineData("std_msgs/String", "png")]
    [InlineData("std_msgs/String", "cbor")]
    [InlineData("std_msgs/msg/String", "png")]
    [InlineData("std_msgs/msg/String", "cbor")]
    public async Task Roslibjs_subscribing_with_compression_gets_the_text_we_publish_unchanged(string type, string compression)
    {
        await using var run = await InteropSession.StartAsync("chatter");
        string topic = run.Name;
        NodePeer subscriber = await run.StartReadyPeerAsync("topic-subscriber.mjs", "--topic", topic, "--type", type, "--compression", compression);
        RosSocket socket = await run.ConnectAsync();

        string id = socket.Advertise(topic, type);
        await socket.PublishAsync(id, new Ros2String { data = Payloads.Text });

        Assert.Equal(Payloads.Text, (await subscriber.EndsWithAsync("message")).Str("data"));
        run.AssertBridgeLoggedNoErrors();
    }

    [Theory]
    [InlineData("sensor_msgs/Image", "png", "base64")]
    [InlineData("sensor_msgs/Image", "cbor", "bytes")]
    [InlineData("sensor_msgs/msg/Image", "png", "base64")]
    [InlineData("sensor_msgs/msg/Image", "cbor", "bytes")]
    public async Task Roslibjs_subscribing_with_compression_gets_a_1_MiB_image_intact(string type, string compression, string dataForm)
    {
        await using var run = await InteropSession.StartAsync("camera");
        string topic = run.Name;
        NodePeer subscriber = await run.StartReadyPeerAsync("topic-subscriber.mjs", "--topic", topic, "--type", type, "--image", "1", "--compression", compression);
        RosSocket socket = await run.ConnectAsync();
        byte[] data = Payloads.PatternBytes(Payloads.ImageSide * Payloads.ImageSide);
        const uint side = Payloads.ImageSide;
        bool ros1 = !type.Contains("/msg/", StringComparison.Ordinal);
        Message image = ros1
            ? new Ros1Image { width = side, height = side, encoding = "mono8", step = side, data = data, header = { frame_id = Payloads.FrameId, seq = 3, stamp = { secs = 1_700_000_000 } } }
            : new Ros2Image { width = side, height = side, encoding = "mono8", step = side, data = data, header = { frame_id = Payloads.FrameId, stamp = { sec = 1_700_000_000 } } };

        await socket.PublishAsync(socket.Advertise(topic, type), image);
        JsonElement received = await subscriber.EndsWithAsync("message");

        // With cbor, uint8[] is a CBOR byte string, which roslibjs hands over as a Uint8Array, as from the real bridge.
        Assert.Equal(dataForm, received.Str("data_form"));
        Assert.Equal(data.Length, received.At("data_bytes").GetInt32());
        Assert.Equal(Payloads.Sha256(data), received.Str("data_sha256"));
        Assert.Equal(Payloads.ImageSide, received.At("width").GetInt32());
        Assert.Equal("mono8", received.Str("encoding"));
        Assert.Equal(Payloads.FrameId, received.At("header").Str("frame_id"));
        Assert.Equal(1_700_000_000, received.At("header", "stamp", ros1 ? "secs" : "sec").GetInt32());
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task Roslibjs_subscribing_with_cbor_raw_gets_the_ROS_1_serialized_bytes_of_the_text_we_publish()
    {
        await using var run = await InteropSession.StartAsync("chatter");
        string topic = run.Name;
        NodePeer subscriber = await run.StartReadyPeerAsync("topic-subscriber.mjs", "--topic", topic, "--type", "std_msgs/String", "--compression", "cbor-raw");
        RosSocket socket = await run.ConnectAsync();
        long before = DateTimeOffset.UtcNow.ToUnixTimeSeconds();

        await socket.PublishAsync(socket.Advertise(topic, "std_msgs/String"), new Ros2String { data = Payloads.Text });
        JsonElement received = await subscriber.EndsWithAsync("message");

        byte[] utf8 = System.Text.Encoding.UTF8.GetBytes(Payloads.Text);
        Assert.Equal("bytes", received.Str("bytes_form"));
        Assert.Equal(Convert.ToBase64String(BitConverter.GetBytes(utf8.Length).Concat(utf8).ToArray()), received.Str("bytes"));
        Assert.InRange(received.At("secs").GetInt64(), before, DateTimeOffset.UtcNow.ToUnixTimeSeconds());
        run.AssertBridgeLoggedNoErrors();
    }
}

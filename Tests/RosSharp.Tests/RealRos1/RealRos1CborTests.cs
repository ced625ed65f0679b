namespace RosSharp.Tests.RealRos1;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Net.WebSockets;
using System.Text;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge.Compression;
using RosSharp.Bridge.Types;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.RosBridgeClient.Serializers.Cbor;
using RosSharp.Tests.Bridge;
using RosSharp.Tests.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Sensor = RosSharp.RosBridgeClient.MessageTypes.Sensor;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

// compression: "cbor" from the real ROS 1 rosbridge: its frame of a message must be the one our
// bridge makes of the same message (byte for byte), and the client must read it straight into
// the message class, equal to what it reads from the real bridge's JSON of the same message.
[TestKind(Kind.RealRos)]
public class RealRos1CborTests
{
    private readonly ITestOutputHelper output;

    public RealRos1CborTests(ITestOutputHelper output) => this.output = output;

    public static TheoryData<string> Kinds => new() { "image", "laser_scan", "float32_array", "int16_array" };

    [RealRos1Theory]
    [MemberData(nameof(Kinds))]
    public Task The_real_bridges_cbor_frame_is_our_bridges_frame_and_reads_directly_as_its_JSON_message(string kind)
    {
        byte[] pixels = Enumerable.Range(0, 3000).Select(i => (byte)(i * 7)).ToArray();
        return kind switch
        {
            "image" => CheckAsync(kind, new Sensor.Image { header = { frame_id = "cam ✓", stamp = { secs = 1_700_000_000, nsecs = 5 } }, height = 30, width = 100, encoding = "mono8", step = 100, data = pixels }),
            "laser_scan" => CheckAsync(kind, new Sensor.LaserScan { header = { frame_id = "laser" }, angle_min = -1.5f, angle_max = 1.5f, angle_increment = 0.1f, range_max = 30, ranges = new[] { 0.5f, 1.25f, 29.75f }, intensities = new[] { 100f, 0f } }),
            "float32_array" => CheckAsync(kind, new Std.Float32MultiArray { layout = { dim = new[] { new Std.MultiArrayDimension { label = "x", size = 3, stride = 3 } }, data_offset = 1 }, data = new[] { 1.5f, -2f, 0.1f } }),
            _ => CheckAsync(kind, new Std.Int16MultiArray { data = new short[] { short.MinValue, -1, 0, short.MaxValue } }),
        };
    }

    private async Task CheckAsync<T>(string kind, T sample)
        where T : Message
    {
        Type type = typeof(T);
        string rosType = Message.GetRosMessageName(type);
        string topic = UniqueName.For("/rossharp_cbor");
        await using RawClient jsonSubscriber = await RawClient.ConnectAsync(RealRos1.Uri!);
        await using RawClient cborSubscriber = await RawClient.ConnectAsync(RealRos1.Uri!);
        await jsonSubscriber.SendAsync(new { op = "subscribe", topic, type = rosType });
        await cborSubscriber.SendAsync(new { op = "subscribe", topic, type = rosType, compression = "cbor" });
        using var stop = new CancellationTokenSource();
        var jsonFrames = new ConcurrentQueue<byte[]>();
        var cborFrames = new ConcurrentQueue<byte[]>();
        // Each ends when its connection closes at the end of the test.
        _ = Collect(jsonSubscriber, jsonFrames, stop.Token);
        _ = Collect(cborSubscriber, cborFrames, stop.Token);
        await using RosSocket publisher = await RealRos1.ConnectAsync(output);
        string id = publisher.Advertise<T>(topic);

        // The real bridge's ROS subscriptions connect to the publisher in their own time: publish
        // until each subscriber has one, then a few more, and pair the frames by the message's seq.
        using var deadline = new CancellationTokenSource(TimeSpan.FromSeconds(30));
        while (jsonFrames.IsEmpty || cborFrames.IsEmpty)
        {
            deadline.Token.ThrowIfCancellationRequested();
            await publisher.PublishAsync(id, sample);
            await Task.Delay(TimeSpan.FromMilliseconds(100), deadline.Token);
        }

        for (int i = 0; i < 3; i++)
        {
            await publisher.PublishAsync(id, sample);
        }

        (JsonElement msg, byte[] frame) = await PairAsync(jsonFrames, cborFrames, deadline.Token);
        stop.Cancel();
        output.WriteLine($"{kind}: JSON msg {msg.GetRawText().Length} characters, cbor frame {frame.Length} bytes");

        byte[] ours = JsonToCbor.Publish(topic, msg, TypeRegistry.Standard.Message(rosType)!.Shapes, frame.Length);
        Assert.Equal(Convert.ToHexString(frame), Convert.ToHexString(ours));
        foreach (string name in new[] { "microsoft", "newtonsoft" })
        {
            ISerializer serializer = SerializerCases.ByName(name);
            bool ignoreCase = serializer is NewtonsoftSerializer;
            object fromJson = MessageJsonTests.Deserialize(serializer, type, msg.GetRawText());
            Assert.True(MessageCborTests.TryReadDirectly(type, MessageCborTests.MsgOf(frame), ignoreCase, out object? direct), $"{kind} fell back to the JSON route with {name}.");
            object viaEnvelope = MessageCborTests.Deserialize(CborIncomingMessage.Read(frame, serializer, ignoreCase).GetPayload("msg")!, type);
            Assert.Equal(Write(serializer, fromJson), Write(serializer, direct!));
            Assert.Equal(Write(serializer, fromJson), Write(serializer, viaEnvelope));
        }
    }

    private static async Task Collect(RawClient client, ConcurrentQueue<byte[]> frames, CancellationToken stop)
    {
        try
        {
            while (!stop.IsCancellationRequested)
            {
                (WebSocketMessageType _, byte[] bytes) = await client.ReceiveFrameAsync(TimeSpan.FromSeconds(60));
                frames.Enqueue(bytes);
            }
        }
        catch (Exception e) when (e is OperationCanceledException or InvalidOperationException or WebSocketException or ObjectDisposedException)
        {
            // The test is over: the connection was closed under the reader.
        }
    }

    // The JSON message and the cbor frame of the same publish: the same header seq, or for types
    // without a header any of them (every publish is the same message).
    private static async Task<(JsonElement Msg, byte[] Frame)> PairAsync(ConcurrentQueue<byte[]> json, ConcurrentQueue<byte[]> cbor, CancellationToken deadline)
    {
        while (true)
        {
            foreach (byte[] text in json.ToArray())
            {
                JsonElement msg = JsonDocument.Parse(text).RootElement.GetProperty("msg");
                long? seq = msg.TryGetProperty("header", out JsonElement header) ? header.GetProperty("seq").GetInt64() : null;
                foreach (byte[] frame in cbor.ToArray())
                {
                    if (seq is null || CborIncomingMessage.Read(frame, MicrosoftSerializer.Instance, false).GetPayload("msg")!.Deserialize<WithHeader>().header.seq == seq)
                    {
                        return (msg, frame);
                    }
                }
            }

            await Task.Delay(TimeSpan.FromMilliseconds(50), deadline);
        }
    }

    /// <summary>Any message with a ROS 1 header, read for its header alone.</summary>
    public sealed class WithHeader
    {
        public Std.Header header { get; set; } = new();
    }

    private static string Write(ISerializer serializer, object value) => Encoding.UTF8.GetString(serializer.Serialize(value));
}

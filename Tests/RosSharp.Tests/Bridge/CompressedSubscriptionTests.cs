namespace RosSharp.Tests.Bridge;

using System;
using System.Buffers.Binary;
using System.Formats.Cbor;
using System.Linq;
using System.Net.WebSockets;
using System.Text;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Sensor = RosSharp.RosBridgeClient.MessageTypes.Sensor;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// Subscriptions with <c>compression</c> through the embedded bridge: our RosSocket, on both
/// transports and with both serializers, gets the same messages as without compression, and the
/// bridge sends them in the real rosbridge's shapes (binary CBOR frames, op <c>png</c>).
/// </summary>
[TestKind(Kind.Integration)]
public class CompressedSubscriptionTests : IClassFixture<BridgeFixture>
{
    private static readonly TimeSpan Generous = TimeSpan.FromSeconds(30);
    private readonly BridgeFixture bridge;
    private readonly ITestOutputHelper output;

    public CompressedSubscriptionTests(BridgeFixture bridge, ITestOutputHelper output)
    {
        this.bridge = bridge;
        this.output = output;
    }

    public static TheoryData<string, string, string> Cases
    {
        get
        {
            var data = new TheoryData<string, string, string>();
            foreach (string transport in TestTransports.Names)
            {
                foreach (string serializer in SerializerCases.Names)
                {
                    foreach (string compression in new[] { "png", "cbor" })
                    {
                        data.Add(transport, serializer, compression);
                    }
                }
            }

            return data;
        }
    }

    [Theory]
    [MemberData(nameof(Cases))]
    public async Task A_compressed_subscriber_gets_the_same_texts_and_images_as_a_plain_one(string transport, string serializer, string compression)
    {
        string texts = Names.Unique("/texts");
        string images = Names.Unique("/images");
        await using RosSocket subscriber = await TestTransports.ConnectAsync(transport, serializer, bridge.Uri, output);
        await using RosSocket plain = await BridgeClient.ConnectAsync(bridge.Uri);
        var compressedTexts = new Inbox<string>();
        var plainTexts = new Inbox<string>();
        var compressedImages = new Inbox<Sensor.Image>();
        var plainImages = new Inbox<Sensor.Image>();
        subscriber.Subscribe<Std.String>(texts, m => compressedTexts.Add(m.data), compression: compression);
        subscriber.Subscribe<Sensor.Image>(images, m => compressedImages.Add(m), compression: compression);
        plain.Subscribe<Std.String>(texts, m => plainTexts.Add(m.data));
        plain.Subscribe<Sensor.Image>(images, m => plainImages.Add(m));
        await subscriber.CaughtUpAsync();
        await plain.CaughtUpAsync();

        string[] sent = { "hello", "héllo wörld ✓ 日本語 \"q\" \\ \n", "", new string('x', 70_000) };
        string textId = plain.Advertise<Std.String>(texts);
        foreach (string text in sent)
        {
            await plain.PublishAsync(textId, new Std.String { data = text });
        }

        byte[] pixels = Payloads(300_000);
        var image = new Sensor.Image { width = 600, height = 500, encoding = "mono8", step = 600, data = pixels, header = { frame_id = "cam", seq = 4, stamp = { secs = 1_700_000_000, nsecs = 7 } } };
        await plain.PublishAsync(plain.Advertise<Sensor.Image>(images), image);

        Assert.Equal(sent, await compressedTexts.TakeAsync(sent.Length, Generous));
        Assert.Equal(sent, await plainTexts.TakeAsync(sent.Length, Generous));
        Sensor.Image expected = await plainImages.NextAsync(Generous);
        Sensor.Image actual = await compressedImages.NextAsync(Generous);
        Assert.Equal(pixels, expected.data);
        Assert.Equal(JsonSerializer.Serialize(expected), JsonSerializer.Serialize(actual));
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_cbor_subscriber_gets_typed_arrays_and_nested_messages_as_a_plain_one(string transport, string serializer)
    {
        // The bridge writes these by their definitions: float32[] as typed arrays, the
        // PointField[] list of maps, uint8[] as a byte string; the client reads them directly.
        string scans = Names.Unique("/scans");
        string clouds = Names.Unique("/clouds");
        await using RosSocket subscriber = await TestTransports.ConnectAsync(transport, serializer, bridge.Uri, output);
        await using RosSocket plain = await BridgeClient.ConnectAsync(bridge.Uri);
        var cborScans = new Inbox<Sensor.LaserScan>();
        var plainScans = new Inbox<Sensor.LaserScan>();
        var cborClouds = new Inbox<Sensor.PointCloud2>();
        var plainClouds = new Inbox<Sensor.PointCloud2>();
        subscriber.Subscribe<Sensor.LaserScan>(scans, cborScans.Add, compression: "cbor");
        subscriber.Subscribe<Sensor.PointCloud2>(clouds, cborClouds.Add, compression: "cbor");
        plain.Subscribe<Sensor.LaserScan>(scans, plainScans.Add);
        plain.Subscribe<Sensor.PointCloud2>(clouds, plainClouds.Add);
        await subscriber.CaughtUpAsync();
        await plain.CaughtUpAsync();

        var scan = new Sensor.LaserScan { header = { frame_id = "laser ✓", seq = 2 }, angle_min = -1.5f, angle_increment = 0.25f, range_max = 30, ranges = Enumerable.Range(0, 1000).Select(i => i * 0.03f).ToArray(), intensities = new[] { 1e-3f, 3e38f } };
        var cloud = new Sensor.PointCloud2
        {
            header = { frame_id = "map" },
            height = 1,
            width = 2,
            fields = new[] { new Sensor.PointField { name = "x", offset = 0, datatype = 7, count = 1 }, new Sensor.PointField { name = "y", offset = 4, datatype = 7, count = 1 } },
            point_step = 8,
            row_step = 16,
            data = Payloads(16),
            is_dense = true,
        };
        await plain.PublishAsync(plain.Advertise<Sensor.LaserScan>(scans), scan);
        await plain.PublishAsync(plain.Advertise<Sensor.PointCloud2>(clouds), cloud);

        Sensor.LaserScan scanViaCbor = await cborScans.NextAsync(Generous);
        Sensor.PointCloud2 cloudViaCbor = await cborClouds.NextAsync(Generous);
        Assert.Equal(scan.ranges, scanViaCbor.ranges);
        Assert.Equal(cloud.data, cloudViaCbor.data);
        Assert.Equal(JsonSerializer.Serialize(await plainScans.NextAsync(Generous)), JsonSerializer.Serialize(scanViaCbor));
        Assert.Equal(JsonSerializer.Serialize(await plainClouds.NextAsync(Generous)), JsonSerializer.Serialize(cloudViaCbor));
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_cbor_raw_subscriber_gets_the_ROS_1_serialized_bytes_of_a_string(string transport, string serializer)
    {
        string topic = Names.Unique("/raw");
        await using RosSocket subscriber = await TestTransports.ConnectAsync(transport, serializer, bridge.Uri, output);
        await using RosSocket publisher = await BridgeClient.ConnectAsync(bridge.Uri);
        var inbox = new Inbox<SerializedMessage>();
        subscriber.Subscribe<SerializedMessage>(topic, Std.String.RosMessageName, inbox.Add, compression: "cbor-raw");
        await subscriber.CaughtUpAsync();
        long before = DateTimeOffset.UtcNow.ToUnixTimeSeconds();

        string id = publisher.Advertise<Std.String>(topic);
        await publisher.PublishAsync(id, new Std.String { data = "héllo" });
        SerializedMessage raw = await inbox.NextAsync(Generous);

        byte[] utf8 = Encoding.UTF8.GetBytes("héllo");
        Assert.Equal(BitConverter.GetBytes(utf8.Length).Concat(utf8), raw.bytes);
        Assert.InRange(raw.secs, before, DateTimeOffset.UtcNow.ToUnixTimeSeconds());
        Assert.InRange(raw.nsecs, 0, 999_999_999);
    }

    [Fact]
    public async Task Cbor_raw_for_a_type_the_bridge_cannot_serialize_is_refused_with_a_status_naming_it()
    {
        string topic = Names.Unique("/raw_image");
        await using RosSocket subscriber = await BridgeClient.ConnectAsync(bridge.Uri);
        var statuses = new Inbox<RosStatusMessage>();
        subscriber.StatusReceived += (_, status) => statuses.Add(status);
        var inbox = new Inbox<SerializedMessage>();
        subscriber.Subscribe<SerializedMessage>(topic, Sensor.Image.RosMessageName, inbox.Add, compression: "cbor-raw");

        RosStatusMessage refusal = await statuses.NextAsync();

        Assert.Equal("error", refusal.Level);
        Assert.Contains("sensor_msgs/Image", refusal.Text);
        Assert.Contains("cbor-raw", refusal.Text);
        await using RosSocket publisher = await BridgeClient.ConnectAsync(bridge.Uri);
        await publisher.PublishAsync(publisher.Advertise<Sensor.Image>(topic), new Sensor.Image { data = new byte[] { 1, 2 } });
        await subscriber.CaughtUpAsync();
        Assert.False(inbox.TryTake(out _));
    }

    [Fact]
    public async Task A_message_that_does_not_fit_its_type_is_refused_to_its_publisher_and_never_reaches_a_cbor_raw_subscriber()
    {
        // The bridge knows std_msgs/String's definition, so it refuses the misfit at publish, as rosbridge does.
        string topic = Names.Unique("/raw_misfit");
        await using RosSocket subscriber = await BridgeClient.ConnectAsync(bridge.Uri);
        var statuses = new Inbox<RosStatusMessage>();
        subscriber.StatusReceived += (_, status) => statuses.Add(status);
        var inbox = new Inbox<SerializedMessage>();
        subscriber.Subscribe<SerializedMessage>(topic, Std.String.RosMessageName, inbox.Add, compression: "cbor-raw");
        await subscriber.CaughtUpAsync();
        await using RawClient publisher = await RawClient.ConnectAsync(bridge.Uri);
        await publisher.SendAsync(new { op = "advertise", topic, type = "std_msgs/String" });
        await publisher.SendAsync(new { op = "publish", topic, msg = new { data = 5 } });
        JsonElement refusal = await publisher.ExpectAsync("status");
        await publisher.SendAsync(new { op = "publish", topic, msg = new { data = "fits" } });

        SerializedMessage fitting = await inbox.NextAsync();

        Assert.Equal("error", refusal.Str("level"));
        Assert.Contains("std_msgs/String needs a string (string) for field 'data'", refusal.Str("msg"));
        Assert.Equal(new byte[] { 4, 0, 0, 0, (byte)'f', (byte)'i', (byte)'t', (byte)'s' }, fitting.bytes);
        Assert.False(inbox.TryTake(out _));
        Assert.False(statuses.TryTake(out _));
    }

    [Fact]
    public async Task The_client_refuses_compressions_and_types_that_cannot_work_before_sending_anything()
    {
        string topic = Names.Unique("/refused");
        await using RosSocket socket = await BridgeClient.ConnectAsync(bridge.Uri);

        Assert.Throws<NotSupportedException>(() => socket.Subscribe<Std.String>(topic, _ => { }, compression: "gzip"));
        Assert.Throws<ArgumentException>(() => socket.Subscribe<Std.String>(topic, _ => { }, compression: "cbor-raw"));
        Assert.Throws<ArgumentException>(() => socket.Subscribe<SerializedMessage>(topic, Std.String.RosMessageName, _ => { }, compression: "cbor"));
        socket.Subscribe<Std.String>(topic, _ => { }, compression: "cbor");
        Assert.Throws<InvalidOperationException>(() => socket.Subscribe<SerializedMessage>(topic, Std.String.RosMessageName, _ => { }, compression: "cbor-raw"));
    }

    [Fact]
    public async Task Cbor_goes_out_as_one_binary_frame_with_byte_strings_and_typed_arrays_as_rosbridge_sends_it()
    {
        string images = Names.Unique("/wire_image");
        string floats = Names.Unique("/wire_floats");
        await using RawClient raw = await RawClient.ConnectAsync(bridge.Uri);
        await raw.SendAsync(new { op = "subscribe", id = "s1", topic = images, type = "sensor_msgs/Image", compression = "cbor" });
        await raw.SendAsync(new { op = "subscribe", id = "s2", topic = floats, type = "std_msgs/Float32MultiArray", compression = "cbor" });
        await raw.CaughtUpAsync();
        await using RosSocket publisher = await BridgeClient.ConnectAsync(bridge.Uri);
        await publisher.PublishAsync(publisher.Advertise<Sensor.Image>(images), new Sensor.Image { width = 2, height = 1, step = 2, encoding = "mono8", data = new byte[] { 7, 250 } });
        await using RawClient floatPublisher = await RawClient.ConnectAsync(bridge.Uri);
        await floatPublisher.SendAsync(new { op = "advertise", topic = floats, type = "std_msgs/Float32MultiArray" });
        await floatPublisher.SendAsync(new { op = "publish", topic = floats, msg = new { layout = new { dim = Array.Empty<object>(), data_offset = 0 }, data = new[] { 1.5, -2, 0.25 } } });

        (WebSocketMessageType imageKind, byte[] imageFrame) = await raw.ReceiveFrameAsync();
        (WebSocketMessageType floatKind, byte[] floatFrame) = await raw.ReceiveFrameAsync();

        Assert.Equal(WebSocketMessageType.Binary, imageKind);
        var image = new CborReader(imageFrame);
        Assert.Equal(3, image.ReadStartMap());
        Assert.Equal(("op", "publish"), (image.ReadTextString(), image.ReadTextString()));
        Assert.Equal(("topic", images), (image.ReadTextString(), image.ReadTextString()));
        Assert.Equal("msg", image.ReadTextString());
        image.ReadStartMap();
        byte[]? data = null;
        while (image.PeekState() != CborReaderState.EndMap)
        {
            string field = image.ReadTextString();
            if (field == "data")
            {
                data = image.ReadByteString();
            }
            else if (field == "width")
            {
                Assert.Equal(2u, image.ReadUInt32());
            }
            else
            {
                image.SkipValue();
            }
        }

        Assert.Equal(new byte[] { 7, 250 }, data);

        Assert.Equal(WebSocketMessageType.Binary, floatKind);
        var array = new CborReader(floatFrame);
        array.ReadStartMap();
        array.SkipValue(); // op
        array.SkipValue();
        array.SkipValue(); // topic
        array.SkipValue();
        array.ReadTextString();
        array.ReadStartMap();
        Assert.Equal("layout", array.ReadTextString());
        array.SkipValue();
        Assert.Equal("data", array.ReadTextString());
        Assert.Equal((CborTag)85, array.ReadTag());
        byte[] packed = array.ReadByteString();
        Assert.Equal(12, packed.Length);
        Assert.Equal(1.5f, BinaryPrimitives.ReadSingleLittleEndian(packed));
        Assert.Equal(-2f, BinaryPrimitives.ReadSingleLittleEndian(packed.AsSpan(4)));
        Assert.Equal(0.25f, BinaryPrimitives.ReadSingleLittleEndian(packed.AsSpan(8)));
    }

    [Fact]
    public async Task Png_goes_out_as_op_png_whose_pixels_are_the_publish_padded_with_newlines()
    {
        string topic = Names.Unique("/wire_png");
        await using RawClient raw = await RawClient.ConnectAsync(bridge.Uri);
        await raw.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String", compression = "png" });
        await raw.CaughtUpAsync();
        await using RosSocket publisher = await BridgeClient.ConnectAsync(bridge.Uri);
        await publisher.PublishAsync(publisher.Advertise<Std.String>(topic), new Std.String { data = "abc" });

        JsonElement png = await raw.ExpectAsync("png");
        byte[] file = Convert.FromBase64String(png.Str("data")!);
        byte[] pixels = RosSharp.RosBridgeProtocol.Compression.PngText.Decode(png.Str("data")!, 1 << 20);

        string json = $$$"""{"op":"publish","topic":"{{{topic}}}","msg":{"data":"abc"}}""";
        Assert.Equal(json, Encoding.UTF8.GetString(pixels));
        int width = (int)Math.Floor(Math.Sqrt(json.Length / 3.0));
        Assert.Equal(width, BinaryPrimitives.ReadInt32BigEndian(file.AsSpan(16)));
        Assert.Equal((int)Math.Ceiling(json.Length / 3.0 / width), BinaryPrimitives.ReadInt32BigEndian(file.AsSpan(20)));
    }

    private static byte[] Payloads(int length) => Enumerable.Range(0, length).Select(i => (byte)((i * 2654435761L) >> 24)).ToArray();
}

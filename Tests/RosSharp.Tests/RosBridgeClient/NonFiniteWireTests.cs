namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Buffers;
using System.Text;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;
using Sensor = RosSharp.RosBridgeClient.MessageTypes.Sensor;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// A scan with infinite and NaN ranges on the wire: as the bare words NaN, Infinity and
/// -Infinity, which Python's json (and so rosbridge) reads. As <c>null</c>, the real bridge
/// refuses the float field and drops the whole message without a word.
/// </summary>
[TestKind(Kind.Unit)]
public class NonFiniteWireTests
{
    private const string Golden = """{"header":{"seq":0,"stamp":{"secs":0,"nsecs":0},"frame_id":"laser"},"angle_min":-1,"angle_max":1,"angle_increment":0.5,"time_increment":0,"scan_time":0,"range_min":0,"range_max":30,"ranges":[Infinity,-Infinity,NaN,1.5],"intensities":[NaN]}""";

    private static Sensor.LaserScan Scan() => new()
    {
        header = { frame_id = "laser" },
        angle_min = -1,
        angle_max = 1,
        angle_increment = 0.5f,
        range_max = 30,
        ranges = new[] { float.PositiveInfinity, float.NegativeInfinity, float.NaN, 1.5f },
        intensities = new[] { float.NaN },
    };

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void A_laser_scan_with_infinite_and_NaN_ranges_is_written_with_the_bare_words(string serializer)
    {
        string json = Encoding.UTF8.GetString(SerializerCases.ByName(serializer).Serialize(Scan()));

        Assert.Equal(Golden, json);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void The_pooled_publish_path_writes_the_same_bare_words(string serializer)
    {
        var publication = new RosSharp.RosBridgeClient.Operations.Publication { id = "p", topic = "/scan", msg = Scan() };
        (byte[] rented, int length) = serializer == "newtonsoft" ? NewtonsoftSerializer.SerializePooled(publication) : MicrosoftSerializer.SerializePooled(publication);
        try
        {
            Assert.Equal("""{"op":"publish","id":"p","topic":"/scan","msg":""" + Golden + "}", Encoding.UTF8.GetString(rented, 0, length));
        }
        finally
        {
            ArrayPool<byte>.Shared.Return(rented);
        }
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void A_laser_scan_with_infinite_and_NaN_ranges_round_trips(string serializer)
    {
        ISerializer json = SerializerCases.ByName(serializer);

        Sensor.LaserScan back = json.Deserialize<Sensor.LaserScan>(json.Serialize(Scan()));
        IncomingMessage envelope = json.Parse(Encoding.UTF8.GetBytes("""{"op":"publish","topic":"/scan","msg":""" + Golden + "}"));
        Sensor.LaserScan fromEnvelope = envelope.GetPayload("msg")!.Deserialize<Sensor.LaserScan>();

        foreach (Sensor.LaserScan scan in new[] { back, fromEnvelope })
        {
            Assert.Equal(4, scan.ranges.Length);
            Assert.Equal(float.PositiveInfinity, scan.ranges[0]);
            Assert.Equal(float.NegativeInfinity, scan.ranges[1]);
            Assert.True(float.IsNaN(scan.ranges[2]));
            Assert.Equal(1.5f, scan.ranges[3]);
            Assert.True(float.IsNaN(Assert.Single(scan.intensities)));
            Assert.Equal(30f, scan.range_max);
        }
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void A_float_field_read_as_null_is_NaN_but_a_null_string_array_or_message_is_refused(string serializer)
    {
        ISerializer json = SerializerCases.ByName(serializer);

        Assert.True(double.IsNaN(json.Deserialize<Std.Float64>(Encoding.UTF8.GetBytes("""{"data":null}""")).data));
        foreach (string refused in new[] { """{"data":null}""" })
        {
            var e = Assert.Throws<RosSerializationException>(() => json.Deserialize<Std.String>(Encoding.UTF8.GetBytes(refused)));
            Assert.Contains("data", e.Message, StringComparison.Ordinal);
        }

        Assert.Throws<RosSerializationException>(() => json.Deserialize<Sensor.LaserScan>(Encoding.UTF8.GetBytes("""{"ranges":null}""")));
        Assert.Throws<RosSerializationException>(() => json.Deserialize<Sensor.LaserScan>(Encoding.UTF8.GetBytes("""{"header":null}""")));
        Assert.Throws<RosSerializationException>(() => json.Deserialize<Sensor.LaserScan>(Encoding.UTF8.GetBytes("""{"header":{"frame_id":null}}""")));
        Assert.Throws<RosSerializationException>(() => json.Deserialize<Std.Int32>(Encoding.UTF8.GetBytes("""{"data":null}""")));
        Assert.Throws<RosSerializationException>(() => json.Deserialize<Std.Int32>(Encoding.UTF8.GetBytes("""{"data":"5"}""")));
        Assert.Throws<RosSerializationException>(() => json.Deserialize<Std.Float64>(Encoding.UTF8.GetBytes("""{"data":"5"}""")));
        Assert.Equal("", json.Deserialize<Std.String>(Encoding.UTF8.GetBytes("{}")).data);
    }
}

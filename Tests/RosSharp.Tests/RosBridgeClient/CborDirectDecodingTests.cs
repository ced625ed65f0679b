namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Buffers.Binary;
using System.Formats.Cbor;
using System.Linq;
using System.Text;
using RosSharp.RosBridgeProtocol.Compression;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.RosBridgeClient.Serializers.Cbor;
using RosSharp.Tests.Support;
using Xunit;
using Geometry = RosSharp.RosBridgeClient.MessageTypes.Geometry;
using Sensor = RosSharp.RosBridgeClient.MessageTypes.Sensor;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// The client's direct reading of cbor frames on hand-built frames in rosbridge's forms and in
/// forms only other encoders write (big-endian typed arrays, integers for floats, extra fields,
/// values of the wrong kind): each must give what the JSON route gives — the frame converted to
/// JSON and deserialized, as the client read it before — except for NaN and ±Infinity, which the
/// direct reading keeps where JSON could only say null.
/// </summary>
[TestKind(Kind.Unit)]
public class CborDirectDecodingTests
{
    public static TheoryData<string> Serializers => SerializerCases.Names;

    [Theory]
    [MemberData(nameof(Serializers))]
    public void Empty_byte_strings_typed_arrays_and_lists_read_as_empty_arrays(string serializer)
    {
        byte[] image = Publish(w => Map(w, ("height", x => x.WriteUInt32(0)), ("data", x => x.WriteByteString(Array.Empty<byte>()))));
        byte[] floats = Publish(w => Map(w, ("layout", x => Map(x, ("dim", y => { y.WriteStartArray(0); y.WriteEndArray(); }))), ("data", x => Typed(x, 86, Array.Empty<byte>()))));

        Assert.Empty(DirectAndSame<Sensor.Image>(serializer, image).data);
        Std.Float64MultiArray array = DirectAndSame<Std.Float64MultiArray>(serializer, floats);
        Assert.Empty(array.data);
        Assert.Empty(array.layout.dim);
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void Every_numeric_typed_array_rosbridge_writes_and_its_big_endian_twin_read_into_the_array_field(string serializer)
    {
        Assert.Equal(new sbyte[] { -128, 127, -1 }, Data<Std.Int8MultiArray, sbyte[]>(serializer, 72, new byte[] { 0x80, 0x7F, 0xFF }, m => m.data));
        Assert.Equal(new byte[] { 0, 255 }, Data<Std.UInt8MultiArray, byte[]>(serializer, 64, new byte[] { 0, 255 }, m => m.data));
        Assert.Equal(new byte[] { 9 }, Data<Std.UInt8MultiArray, byte[]>(serializer, 68, new byte[] { 9 }, m => m.data));
        Assert.Equal(new short[] { short.MinValue, 2 }, Data<Std.Int16MultiArray, short[]>(serializer, 77, Le(2, 0x8000, 2), m => m.data));
        Assert.Equal(new short[] { -2 }, Data<Std.Int16MultiArray, short[]>(serializer, 73, new byte[] { 0xFF, 0xFE }, m => m.data));
        Assert.Equal(new ushort[] { 1, ushort.MaxValue }, Data<Std.UInt16MultiArray, ushort[]>(serializer, 69, Le(2, 1, 0xFFFF), m => m.data));
        Assert.Equal(new ushort[] { 258 }, Data<Std.UInt16MultiArray, ushort[]>(serializer, 65, new byte[] { 1, 2 }, m => m.data));
        Assert.Equal(new[] { int.MinValue, -1 }, Data<Std.Int32MultiArray, int[]>(serializer, 78, Le(4, 0x80000000, 0xFFFFFFFF), m => m.data));
        Assert.Equal(new[] { -3 }, Data<Std.Int32MultiArray, int[]>(serializer, 74, new byte[] { 0xFF, 0xFF, 0xFF, 0xFD }, m => m.data));
        Assert.Equal(new[] { 1u, uint.MaxValue }, Data<Std.UInt32MultiArray, uint[]>(serializer, 70, Le(4, 1, uint.MaxValue), m => m.data));
        Assert.Equal(new[] { 256u }, Data<Std.UInt32MultiArray, uint[]>(serializer, 66, new byte[] { 0, 0, 1, 0 }, m => m.data));
        Assert.Equal(new[] { long.MinValue, 3 }, Data<Std.Int64MultiArray, long[]>(serializer, 79, Le(8, 0x8000000000000000, 3), m => m.data));
        Assert.Equal(new[] { -4L }, Data<Std.Int64MultiArray, long[]>(serializer, 75, new byte[] { 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFC }, m => m.data));
        Assert.Equal(new[] { 1UL, ulong.MaxValue }, Data<Std.UInt64MultiArray, ulong[]>(serializer, 71, Le(8, 1, ulong.MaxValue), m => m.data));
        Assert.Equal(new[] { 257UL }, Data<Std.UInt64MultiArray, ulong[]>(serializer, 67, new byte[] { 0, 0, 0, 0, 0, 0, 1, 1 }, m => m.data));
        Assert.Equal(new[] { 1.5f, -3e38f, 0.1f }, Data<Std.Float32MultiArray, float[]>(serializer, 85, Floats(little: true, 1.5f, -3e38f, 0.1f), m => m.data));
        Assert.Equal(new[] { 2.5f }, Data<Std.Float32MultiArray, float[]>(serializer, 81, Floats(little: false, 2.5f), m => m.data));
        Assert.Equal(new[] { -0.25, 1e300 }, Data<Std.Float64MultiArray, double[]>(serializer, 86, Doubles(little: true, -0.25, 1e300), m => m.data));
        Assert.Equal(new[] { 0.1 }, Data<Std.Float64MultiArray, double[]>(serializer, 82, Doubles(little: false, 0.1), m => m.data));
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void NaN_and_both_infinities_are_kept_where_the_JSON_route_could_only_make_them_NaN(string serializer)
    {
        byte[] array = Publish(w => Map(w, ("data", x => Typed(x, 86, Doubles(little: true, double.NaN, double.PositiveInfinity, double.NegativeInfinity, 1.5)))));
        byte[] floats = Publish(w => Map(w, ("data", x => Typed(x, 85, Floats(little: true, float.NegativeInfinity, float.NaN)))));
        byte[] point = Publish(w => Map(w, ("x", x => x.WriteDouble(double.PositiveInfinity)), ("y", x => x.WriteDouble(double.NaN)), ("z", x => x.WriteDouble(double.NegativeInfinity))));

        Assert.Equal(new[] { double.NaN, double.PositiveInfinity, double.NegativeInfinity, 1.5 }, Direct<Std.Float64MultiArray>(serializer, array).data);
        Assert.Equal(new[] { float.NegativeInfinity, float.NaN }, Direct<Std.Float32MultiArray>(serializer, floats).data);
        Geometry.Point p = Direct<Geometry.Point>(serializer, point);
        Assert.Equal((double.PositiveInfinity, double.NaN, double.NegativeInfinity), (p.x, p.y, p.z));

        // The JSON route, for comparison: null for all three, read back as NaN.
        Assert.Equal(new[] { double.NaN, double.NaN, double.NaN, 1.5 }, ViaJson<Std.Float64MultiArray>(serializer, array).data);
        Geometry.Point q = ViaJson<Geometry.Point>(serializer, point);
        Assert.True(double.IsNaN(q.x) && double.IsNaN(q.y) && double.IsNaN(q.z));
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void Integers_in_float_fields_and_null_floats_read_as_the_JSON_route_reads_them(string serializer)
    {
        byte[] point = Publish(w => Map(w, ("x", x => x.WriteInt64(-7)), ("y", x => x.WriteUInt64(1UL << 53)), ("z", x => x.WriteNull())));
        byte[] floats = Publish(w => Map(w, ("data", x => { x.WriteStartArray(3); x.WriteInt32(2); x.WriteDouble(0.5); x.WriteNull(); x.WriteEndArray(); })));

        Geometry.Point p = DirectAndSame<Geometry.Point>(serializer, point);
        Assert.Equal((-7.0, 9007199254740992.0), (p.x, p.y));
        Assert.True(double.IsNaN(p.z));
        float[] data = DirectAndSame<Std.Float32MultiArray>(serializer, floats).data;
        Assert.Equal(new[] { 2f, 0.5f }, data.Take(2));
        Assert.True(float.IsNaN(data[2]));
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void Unicode_and_escaped_characters_in_strings_read_as_sent(string serializer)
    {
        string[] texts = { SampleMessages.Text, "a\"b\\c\n\t\u0001", "", new string('é', 40_000) };
        foreach (string text in texts)
        {
            Assert.Equal(text, DirectAndSame<Std.String>(serializer, Publish(w => Map(w, ("data", x => x.WriteTextString(text))))).data);
        }
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void Nested_messages_and_arrays_of_them_with_times_and_durations_read_whole(string serializer)
    {
        byte[] poses = Publish(w => Map(
            w,
            ("header", x => Map(x, ("seq", y => y.WriteUInt32(3)), ("stamp", y => Map(y, ("secs", z => z.WriteUInt32(uint.MaxValue)), ("nsecs", z => z.WriteUInt32(999_999_999)))), ("frame_id", y => y.WriteTextString("map")))),
            ("poses", x =>
            {
                x.WriteStartArray(2);
                Map(x, ("position", y => Map(y, ("x", z => z.WriteDouble(1.5)))), ("orientation", y => Map(y, ("w", z => z.WriteDouble(1)))));
                Map(x, ("position", y => Map(y, ("y", z => z.WriteDouble(-2)))));
                x.WriteEndArray();
            })));
        byte[] duration = Publish(w => Map(w, ("secs", x => x.WriteInt32(int.MinValue)), ("nsecs", x => x.WriteInt32(-5))));

        Geometry.PoseArray array = DirectAndSame<Geometry.PoseArray>(serializer, poses);
        Assert.Equal((3u, uint.MaxValue, 999_999_999u, "map"), (array.header.seq, array.header.stamp.secs, array.header.stamp.nsecs, array.header.frame_id));
        Assert.Equal(2, array.poses.Length);
        Assert.Equal((1.5, 1.0, -2.0), (array.poses[0].position.x, array.poses[0].orientation.w, array.poses[1].position.y));
        Assert.Equal(0.0, array.poses[1].orientation.w); // missing: the constructor's default, as in JSON
        Std.Duration d = DirectAndSame<Std.Duration>(serializer, duration);
        Assert.Equal((int.MinValue, -5), (d.secs, d.nsecs));
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void Unknown_fields_of_every_kind_are_skipped_and_member_names_match_as_each_serializer_matches_them(string serializer)
    {
        byte[] extra = Publish(w => Map(
            w,
            ("unknown_map", x => Map(x, ("a", y => y.WriteInt32(1)))),
            ("unknown_bytes", x => x.WriteByteString(new byte[] { 1, 2 })),
            ("unknown_typed", x => Typed(x, 86, Doubles(little: true, 1))),
            ("data", x => x.WriteTextString("kept")),
            ("unknown_list", x => { x.WriteStartArray(1); x.WriteNull(); x.WriteEndArray(); })));
        byte[] otherCase = Publish(w => Map(w, ("DATA", x => x.WriteTextString("any case"))));

        Assert.Equal("kept", DirectAndSame<Std.String>(serializer, extra).data);
        // Newtonsoft matches names in any case, System.Text.Json only exactly: both, as from JSON.
        Assert.Equal(serializer == "newtonsoft" ? "any case" : "", DirectAndSame<Std.String>(serializer, otherCase).data);
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void A_value_of_the_wrong_kind_goes_the_JSON_route_and_fails_or_succeeds_exactly_as_there(string serializer)
    {
        byte[] numberForText = Publish(w => Map(w, ("data", x => x.WriteInt32(5))));
        byte[] nullForInt = Publish(w => Map(w, ("data", x => x.WriteNull())));
        byte[] tooLarge = Publish(w => Map(w, ("data", x => x.WriteInt64(int.MaxValue + 1L))));
        byte[] floatForInt = Publish(w => Map(w, ("data", x => x.WriteDouble(2.0))));
        byte[] textForBytes = Publish(w => Map(w, ("data", x => x.WriteTextString("AAF/"))));

        foreach ((byte[] frame, Type type) in new[] { (numberForText, typeof(Std.String)), (nullForInt, typeof(Std.Int32)), (tooLarge, typeof(Std.Int32)), (floatForInt, typeof(Std.Int32)), (textForBytes, typeof(Sensor.Image)) })
        {
            Assert.False(MessageCborTests.TryReadDirectly(type, MessageCborTests.MsgOf(frame), serializer == "newtonsoft", out _));
            object? viaJson = Outcome(() => MessageCborTests.Deserialize(JsonEnvelope(serializer, frame).GetPayload("msg")!, type));
            object? direct = Outcome(() => MessageCborTests.Deserialize(Envelope(serializer, frame).GetPayload("msg")!, type));
            Assert.Equal(Describe(serializer, viaJson), Describe(serializer, direct));
        }

        Assert.Equal(2, Direct<Std.Int32>(serializer, floatForInt, directly: false).data);
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void The_envelopes_fields_read_as_from_the_JSON_route(string serializer)
    {
        byte[] frame = Frame(w =>
        {
            w.WriteStartMap(9);
            w.WriteTextString("op");
            w.WriteTextString("publish");
            w.WriteTextString("id");
            w.WriteTextString("ïd ✓");
            w.WriteTextString("n");
            w.WriteInt64(-9);
            w.WriteTextString("big");
            w.WriteUInt64(ulong.MaxValue);
            w.WriteTextString("f");
            w.WriteDouble(2.5);
            w.WriteTextString("nan");
            w.WriteDouble(double.NaN);
            w.WriteTextString("b");
            w.WriteBoolean(true);
            w.WriteTextString("bytes");
            w.WriteByteString(new byte[] { 0, 255 });
            w.WriteTextString("msg");
            Map(w, ("data", x => x.WriteTextString("x")));
            w.WriteEndMap();
        });

        IncomingMessage direct = Envelope(serializer, frame);
        IncomingMessage json = JsonEnvelope(serializer, frame);
        foreach (string field in new[] { "op", "id", "n", "big", "f", "nan", "b", "bytes", "msg", "missing" })
        {
            Assert.Equal((json.KindOf(field), json.GetString(field), json.GetInt64(field), json.GetDouble(field), json.GetBoolean(field)), (direct.KindOf(field), direct.GetString(field), direct.GetInt64(field), direct.GetDouble(field), direct.GetBoolean(field)));
        }

        Assert.Equal(json.GetRawText(), direct.GetRawText());
        Assert.Equal(json.GetPayload("msg")!.GetRawText(), direct.GetPayload("msg")!.GetRawText());
        Assert.Equal(json.GetPayload("msg")!.Deserialize<RawJson>().Text, direct.GetPayload("msg")!.Deserialize<RawJson>().Text);
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void A_frame_the_JSON_route_refuses_is_refused_whole_before_any_field_is_read(string serializer)
    {
        byte[] whole = Publish(w => Map(w, ("data", x => x.WriteByteString(new byte[100]))));
        byte[] badTyped = Publish(w => Map(w, ("layout", x => Map(x, ("deep", y => Typed(y, 78, new byte[3]))))));
        byte[] intKey = Publish(w => { w.WriteStartMap(1); w.WriteInt32(1); w.WriteInt32(2); w.WriteEndMap(); });

        foreach (byte[] frame in new[] { whole.AsSpan(0, whole.Length - 10).ToArray(), badTyped, intKey, whole.Concat(new byte[] { 0 }).ToArray() })
        {
            Assert.Throws<FormatException>(() => CborToJson.Convert(frame));
            Assert.Throws<FormatException>(() => Envelope(serializer, frame));
        }
    }

    [Theory]
    [MemberData(nameof(Serializers))]
    public void A_null_string_in_a_cbor_frame_is_refused_as_in_JSON_and_a_null_float_is_NaN(string serializer)
    {
        byte[] nullString = Publish(w => Map(w, ("data", x => x.WriteNull())));

        Assert.Throws<RosSerializationException>(() => Envelope(serializer, nullString).GetPayload("msg")!.Deserialize<Std.String>());
        Assert.Throws<RosSerializationException>(() => ViaJson<Std.String>(serializer, nullString));
        Assert.True(double.IsNaN(Envelope(serializer, nullString).GetPayload("msg")!.Deserialize<Std.Float64>().data));
    }

    private static T DirectAndSame<T>(string serializer, byte[] frame)
        where T : Message
    {
        T direct = Direct<T>(serializer, frame);
        Assert.Equal(Write(serializer, ViaJson<T>(serializer, frame)), Write(serializer, direct));
        return direct;
    }

    /// <summary>Read by the client's path; <paramref name="directly"/>: and proven to need no JSON.</summary>
    private static T Direct<T>(string serializer, byte[] frame, bool directly = true)
        where T : Message
    {
        if (directly)
        {
            Assert.True(CborDecoders.TryRead(MessageCborTests.MsgOf(frame), serializer == "newtonsoft", out T alone));
            Assert.Equal(Write(serializer, alone), Write(serializer, Envelope(serializer, frame).GetPayload("msg")!.Deserialize<T>()));
        }

        return Envelope(serializer, frame).GetPayload("msg")!.Deserialize<T>();
    }

    private static T ViaJson<T>(string serializer, byte[] frame) => JsonEnvelope(serializer, frame).GetPayload("msg")!.Deserialize<T>();

    private static TValue Data<TMessage, TValue>(string serializer, ulong tag, byte[] bytes, Func<TMessage, TValue> data)
        where TMessage : Message =>
        data(DirectAndSame<TMessage>(serializer, Publish(w => Map(w, ("data", x => Typed(x, tag, bytes))))));

    private static IncomingMessage Envelope(string serializer, byte[] frame) =>
        CborIncomingMessage.Read(frame, SerializerCases.ByName(serializer), ignoreCase: serializer == "newtonsoft");

    private static IncomingMessage JsonEnvelope(string serializer, byte[] frame) => SerializerCases.ByName(serializer).Parse(CborToJson.Convert(frame));

    private static object? Outcome(Func<object> read)
    {
        try
        {
            return read();
        }
        catch (RosSerializationException e)
        {
            return e;
        }
    }

    private static string Describe(string serializer, object? outcome) =>
        outcome is RosSerializationException e ? "error: " + e.Message : Write(serializer, outcome!);

    private static string Write(string serializer, object value) => Encoding.UTF8.GetString(SerializerCases.ByName(serializer).Serialize(value));

    private static byte[] Publish(Action<CborWriter> msg) => Frame(w =>
    {
        w.WriteStartMap(3);
        w.WriteTextString("op");
        w.WriteTextString("publish");
        w.WriteTextString("topic");
        w.WriteTextString("/t");
        w.WriteTextString("msg");
        msg(w);
        w.WriteEndMap();
    });

    private static byte[] Frame(Action<CborWriter> write)
    {
        var w = new CborWriter(CborConformanceMode.Lax);
        write(w);
        return w.Encode();
    }

    private static void Map(CborWriter w, params (string Key, Action<CborWriter> Value)[] fields)
    {
        w.WriteStartMap(fields.Length);
        foreach ((string key, Action<CborWriter> value) in fields)
        {
            w.WriteTextString(key);
            value(w);
        }

        w.WriteEndMap();
    }

    private static void Typed(CborWriter w, ulong tag, byte[] bytes)
    {
        w.WriteTag((CborTag)tag);
        w.WriteByteString(bytes);
    }

    private static byte[] Le(int size, params ulong[] values)
    {
        var bytes = new byte[values.Length * size];
        for (int i = 0; i < values.Length; i++)
        {
            Span<byte> e = bytes.AsSpan(i * size, size);
            switch (size)
            {
                case 2:
                    BinaryPrimitives.WriteUInt16LittleEndian(e, (ushort)values[i]);
                    break;
                case 4:
                    BinaryPrimitives.WriteUInt32LittleEndian(e, (uint)values[i]);
                    break;
                default:
                    BinaryPrimitives.WriteUInt64LittleEndian(e, values[i]);
                    break;
            }
        }

        return bytes;
    }

    private static byte[] Floats(bool little, params float[] values) =>
        Ordered(little, 4, values.Select(v => (ulong)(uint)BitConverter.SingleToInt32Bits(v)).ToArray());

    private static byte[] Doubles(bool little, params double[] values) =>
        Ordered(little, 8, values.Select(v => (ulong)BitConverter.DoubleToInt64Bits(v)).ToArray());

    private static byte[] Ordered(bool little, int size, ulong[] bits)
    {
        byte[] bytes = Le(size, bits);
        if (!little)
        {
            for (int i = 0; i < bytes.Length; i += size)
            {
                Array.Reverse(bytes, i, size);
            }
        }

        return bytes;
    }
}

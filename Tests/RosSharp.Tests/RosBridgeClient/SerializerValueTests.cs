namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using System.Linq;
using System.Text;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;
using M = RosSharp.RosBridgeClient.MessageTypes;
using M2 = ros2::RosSharp.RosBridgeClient.MessageTypes;

/// <summary>
/// The value rules of docs/rosbridge-protocol.md, Envelope, in both serializers: numbers in their shortest exact
/// form, NaN and Infinity as <c>null</c> (and <c>null</c> read back as NaN), <c>uint8[]</c> as
/// base64 (a number list accepted on input), text as UTF-8, and mistyped JSON refused with a
/// <see cref="RosSerializationException"/> rather than any other exception.
/// </summary>
[TestKind(Kind.Unit)]
public class SerializerValueTests
{
    public static TheoryData<string, string, string> MalformedFields()
    {
        var cases = new (string Type, string Json)[]
        {
            ("uuid", """{"uuid":[256]}"""),
            ("uuid", """{"uuid":[-1]}"""),
            ("uuid", """{"uuid":[1.5]}"""),
            ("uuid", """{"uuid":"@@ not base64 @@"}"""),
            ("uuid", """{"uuid":{}}"""),
            ("uuid", """{"uuid":true}"""),
            ("int32", """{"data":"7"}"""),
            ("int32", """{"data":2147483648}"""),
            ("int32", """{"data":1.5}"""),
            ("int32", """{"data":true}"""),
            ("int32", """{"data":{}}"""),
            ("int32", """{"data":null}"""),
            ("string", """{"data":5}"""),
            ("string", """{"data":{"a":1}}"""),
            ("string", """{"data":["a"]}"""),
            ("time", """{"secs":-1,"nsecs":0}"""),
            ("numbers", """{"d":"0.1"}"""),
            ("numbers", """{"d":true}"""),
        };
        var data = new TheoryData<string, string, string>();
        foreach (string serializer in SerializerCases.Names)
        {
            foreach ((string type, string json) in cases)
            {
                data.Add(serializer, type, json);
            }
        }

        return data;
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void Floating_point_numbers_are_written_in_their_shortest_exact_form(string serializer)
    {
        var numbers = new Numbers
        {
            d = 0.1,
            f = 0.1f,
            maybe_d = 5,
            maybe_f = -2.5f,
            ds = new[] { 1e20, -1e-7, 5e-324, double.MaxValue, -0.5, 3 },
            fs = new[] { 1e20f, float.MinValue },
        };

        string json = Write(SerializerCases.ByName(serializer), numbers);

        Assert.Equal("""{"d":0.1,"f":0.1,"maybe_d":5,"maybe_f":-2.5,"ds":[1E+20,-1E-07,5E-324,1.7976931348623157E+308,-0.5,3],"fs":[1E+20,-3.4028235E+38]}""", json);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void Floating_point_numbers_survive_a_trip_through_the_other_serializer(string serializer)
    {
        var numbers = new Numbers
        {
            d = 0.1 + 0.2,
            f = 1f / 3,
            maybe_d = -1e20,
            maybe_f = 1e-30f,
            ds = new[] { double.Epsilon, double.MinValue, Math.PI },
            fs = new[] { float.Epsilon, 16777217f },
        };

        Numbers back = Read<Numbers>(SerializerCases.Other(serializer), Write(SerializerCases.ByName(serializer), numbers));

        Assert.Equal(numbers.d, back.d);
        Assert.Equal(numbers.f, back.f);
        Assert.Equal(numbers.maybe_d, back.maybe_d);
        Assert.Equal(numbers.maybe_f, back.maybe_f);
        Assert.Equal(numbers.ds, back.ds);
        Assert.Equal(numbers.fs, back.fs);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void NaN_and_infinity_are_written_as_the_bare_words_rosbridge_reads(string serializer)
    {
        var numbers = new Numbers
        {
            d = double.NaN,
            f = float.PositiveInfinity,
            maybe_d = double.NegativeInfinity,
            maybe_f = float.NaN,
            ds = new[] { double.NaN, 1, double.PositiveInfinity },
            fs = new[] { float.NegativeInfinity },
        };

        string json = Write(SerializerCases.ByName(serializer), numbers);

        Assert.Equal("""{"d":NaN,"f":Infinity,"maybe_d":-Infinity,"maybe_f":NaN,"ds":[NaN,1,Infinity],"fs":[-Infinity]}""", json);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void NaN_and_infinity_are_written_as_null_for_a_strict_JSON_peer_when_asked(string serializer)
    {
        var numbers = new Numbers
        {
            d = double.NaN,
            f = float.PositiveInfinity,
            maybe_d = double.NegativeInfinity,
            maybe_f = float.NaN,
            ds = new[] { double.NaN, 1, double.PositiveInfinity },
            fs = new[] { float.NegativeInfinity },
        };
        ISerializer strict = serializer == "newtonsoft" ? new NewtonsoftSerializer(nonFiniteAsNull: true) : new MicrosoftSerializer(nonFiniteAsNull: true);

        string json = Write(strict, numbers);

        Assert.True(strict is MicrosoftSerializer { NonFiniteAsNull: true } or NewtonsoftSerializer { NonFiniteAsNull: true });
        Assert.Equal("""{"d":null,"f":null,"maybe_d":null,"maybe_f":null,"ds":[null,1,null],"fs":[null]}""", json);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void Null_is_read_as_NaN_for_float_and_double_fields(string serializer)
    {
        Numbers read = Read<Numbers>(SerializerCases.ByName(serializer), """{"d":null,"f":null,"maybe_d":null,"maybe_f":null,"ds":[null,2],"fs":[null]}""");

        Assert.True(double.IsNaN(read.d));
        Assert.True(float.IsNaN(read.f));
        Assert.Null(read.maybe_d);
        Assert.Null(read.maybe_f);
        Assert.True(double.IsNaN(read.ds[0]));
        Assert.Equal(2, read.ds[1]);
        Assert.True(float.IsNaN(read.fs[0]));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void Pythons_bare_NaN_and_Infinity_are_read_as_NaN_and_infinities_and_left_alone_in_strings(string serializer)
    {
        // rosbridge on ROS 2 writes a fixed-size float array (numpy) through json.dumps as is.
        const string Envelope = """{"op": "publish", "topic": "/NaN \"Infinity\" -Infinity", "msg": {"d": NaN, "f": Infinity, "maybe_d": -Infinity, "ds": [NaN, -Infinity, Infinity, 2.5], "fs": [-Infinity]}}""";
        ISerializer format = SerializerCases.ByName(serializer);

        IncomingMessage message = format.Parse(Encoding.UTF8.GetBytes(Envelope));
        Numbers read = message.GetPayload("msg")!.Deserialize<Numbers>();
        Numbers direct = Read<Numbers>(format, Envelope[(Envelope.IndexOf("\"msg\": ", StringComparison.Ordinal) + 7)..^1]);

        Assert.Equal("/NaN \"Infinity\" -Infinity", message.GetString("topic"));
        foreach (Numbers numbers in new[] { read, direct })
        {
            Assert.True(double.IsNaN(numbers.d));
            Assert.Equal(float.PositiveInfinity, numbers.f);
            Assert.Equal(double.NegativeInfinity, numbers.maybe_d);
            Assert.True(double.IsNaN(numbers.ds[0]));
            Assert.Equal(new[] { double.NegativeInfinity, double.PositiveInfinity, 2.5 }, numbers.ds.Skip(1));
            Assert.Equal(new[] { float.NegativeInfinity }, numbers.fs);
        }
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void Uint8_arrays_are_written_as_base64(string serializer)
    {
        ISerializer format = SerializerCases.ByName(serializer);

        Assert.Equal("""{"uuid":"AAF/gP7/"}""", Write(format, new M2.UniqueIdentifier.UUID { uuid = new byte[] { 0, 1, 127, 128, 254, 255 } }));
        Assert.Equal("""{"uuid":""}""", Write(format, new M2.UniqueIdentifier.UUID { uuid = Array.Empty<byte>() }));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void Uint8_arrays_are_read_from_base64_or_from_a_list_of_numbers(string serializer)
    {
        ISerializer format = SerializerCases.ByName(serializer);

        Assert.Equal(new byte[] { 0, 1, 127, 128, 254, 255 }, Read<M2.UniqueIdentifier.UUID>(format, """{"uuid":"AAF/gP7/"}""").uuid);
        Assert.Equal(new byte[] { 0, 1, 127, 128, 254, 255 }, Read<M2.UniqueIdentifier.UUID>(format, """{"uuid":[0,1,127,128,254,255]}""").uuid);
        Assert.Empty(Read<M2.UniqueIdentifier.UUID>(format, """{"uuid":[]}""").uuid);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void Text_is_escaped_only_where_json_requires_it(string serializer)
    {
        var text = new M.Std.String { data = "\"\\/\b\f\n\r\t\u0001\u001f\u007f\u0085\u2028\u2029\ufeff<>&'+`é✓日本語🤖" };

        string json = Write(SerializerCases.ByName(serializer), text);

        Assert.Equal("{\"data\":\"\\\"\\\\/\\b\\f\\n\\r\\t\\u0001\\u001f\u007f\u0085\u2028\u2029\ufeff<>&'+`é✓日本語🤖\"}", json);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void A_lone_surrogate_is_written_as_the_replacement_character(string serializer)
    {
        string json = Write(SerializerCases.ByName(serializer), new M.Std.String { data = "a\ud800b\udc00" });

        Assert.Equal("{\"data\":\"a\ufffdb\ufffd\"}", json);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void Text_survives_a_trip_through_the_other_serializer(string serializer)
    {
        const string data = "\"\\/\b\f\n\r\t\u0000\u001f\u007f\u2028é✓日本語🤖 \\u0041";

        M.Std.String back = Read<M.Std.String>(SerializerCases.Other(serializer), Write(SerializerCases.ByName(serializer), new M.Std.String { data = data }));

        Assert.Equal(data, back.data);
    }

    [Theory]
    [MemberData(nameof(MalformedFields))]
    public void A_mistyped_field_is_refused_with_a_serialization_exception(string serializer, string type, string json)
    {
        ISerializer format = SerializerCases.ByName(serializer);
        Type target = type switch
        {
            "uuid" => typeof(M2.UniqueIdentifier.UUID),
            "int32" => typeof(M.Std.Int32),
            "string" => typeof(M.Std.String),
            "time" => typeof(M.Std.Time),
            _ => typeof(Numbers),
        };
        MessagePayload payload = format.Parse(Encoding.UTF8.GetBytes("{\"op\":\"publish\",\"msg\":" + json + "}")).GetPayload("msg")!;

        Assert.Throws<RosSerializationException>(() => MessageJsonTests.Deserialize(format, target, json));
        Assert.Throws<RosSerializationException>(() =>
        {
            try
            {
                typeof(MessagePayload).GetMethod(nameof(MessagePayload.Deserialize))!.MakeGenericMethod(target).Invoke(payload, null);
            }
            catch (System.Reflection.TargetInvocationException e) when (e.InnerException is not null)
            {
                throw e.InnerException;
            }
        });
    }

    private static string Write(ISerializer serializer, object value) => Encoding.UTF8.GetString(serializer.Serialize(value));

    private static T Read<T>(ISerializer serializer, string json) => serializer.Deserialize<T>(Encoding.UTF8.GetBytes(json));

    /// <summary>A message with the floating-point shapes no shipped message type has yet.</summary>
    public sealed class Numbers : Message
    {
        public const string RosMessageName = "rossharp_tests/Numbers";

        public double d { get; set; }

        public float f { get; set; }

        public double? maybe_d { get; set; }

        public float? maybe_f { get; set; }

        public double[] ds { get; set; } = Array.Empty<double>();

        public float[] fs { get; set; } = Array.Empty<float>();
    }
}

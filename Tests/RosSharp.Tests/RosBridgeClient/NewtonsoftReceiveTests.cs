namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using System.IO;
using System.Linq;
using System.Text;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;
using Xunit;
using M2 = ros2::RosSharp.RosBridgeClient.MessageTypes;

/// <summary>
/// The Newtonsoft serializer reads a received envelope's objects and arrays straight from the
/// UTF-8 frame into their types; everything it reads must be what the token tree it read before
/// gave (the tree is built here as the serializer used to build it): every field, every payload,
/// every raw text, also for JSON that only looks unusual, and the fallbacks for what
/// System.Text.Json's reader will not take.
/// </summary>
[TestKind(Kind.Unit)]
public class NewtonsoftReceiveTests
{
    private static readonly string[] Fields = { "op", "id", "topic", "msg", "n", "x", "missing" };

    public static TheoryData<string, string> Envelopes() => new()
    {
        // Base64 with an escaped slash, and with a space inside, which Convert.FromBase64String allows.
        { "uuid", """{"op":"publish","topic":"/t","msg":{"uuid":"AAF\/gP7\/"}}""" },
        { "uuid", """{"op":"publish","topic":"/t","msg":{"uuid":"AAF/ gP7/"}}""" },
        { "uuid", """{"op":"publish","topic":"/t","msg":{"uuid":[0,1,127,128,254,255]}}""" },
        { "uuid", """{"op":"publish","topic":"/t","msg":{"uuid":""}}""" },
        { "uuid", """{"op":"publish","topic":"/t","msg":{"uuid":"AA=="}}""" },
        // Escapes of every kind, text past ASCII, and an escaped lone surrogate (System.Text.Json refuses it).
        { "string", """{"op":"publish","topic":"/t","msg":{"data":"\"q\" \\ \/ \b\f\n\r\t \u00e9 \ud83d\ude00 grüße 😀"}}""" },
        { "string", """{"op":"publish","topic":"/t","msg":{"data":"lone \ud800 surrogate"}}""" },
        { "string", """{"op":"publish","topic":"/t","msg":{"data":null}}""" },
        // Numbers in every form, nulls for NaN, and whitespace everywhere.
        { "numbers", " {\r\n \"op\" : \"publish\" , \"topic\" : \"/t\" ,\n\t\"msg\" : { \"d\" : 1e2 , \"f\" : -0.0 , \"maybe_d\" : null , \"ds\" : [ 1 , -2 , 3.25e-3 , null , 1E+308 ] , \"fs\" : [ ] } }\n" },
        { "numbers", """{"op":"publish","topic":"/t","msg":{"d":-0,"f":340282346638528859811704183484516925440,"ds":[18446744073709551615]}}""" },
        // Top-level scalars of every kind, a repeated name (the last counts), nested objects and arrays.
        { "cloud", """{"op":"publish","id":"a","id":"b","n":18446744073709551616,"x":[[1,[2]],{"y":{}}],"topic":"/t","msg":{"header":{"stamp":{"sec":1,"nanosec":2},"frame_id":"f"},"height":1,"width":2,"fields":[{"name":"x","offset":0,"datatype":7,"count":1},{"name":"y","offset":4,"datatype":7,"count":1}],"is_bigendian":false,"point_step":8,"row_step":16,"data":"AAECAwQFBgcICQoLDA0ODw==","is_dense":true}}""" },
        { "cloud", """{"op":"publish","n":true,"x":-7,"topic":"/t","msg":{"fields":[],"data":[]}}""" },
        { "cloud", """{"op":"publish","n":2.5,"x":"text","topic":"/t","msg":{}}""" },
    };

    [Theory]
    [MemberData(nameof(Envelopes))]
    public void An_envelope_reads_as_its_token_tree_read_field_for_field(string type, string envelope)
    {
        IncomingMessage read = NewtonsoftSerializer.Instance.Parse(Encoding.UTF8.GetBytes(envelope));
        IncomingMessage tree = TreeOf(envelope);

        Assert.Equal(tree.GetRawText(), read.GetRawText());
        foreach (string field in Fields)
        {
            Assert.Equal(tree.KindOf(field), read.KindOf(field));
            Assert.Equal(tree.GetString(field), read.GetString(field));
            Assert.Equal(tree.GetBoolean(field), read.GetBoolean(field));
            Assert.Equal(tree.GetInt64(field), read.GetInt64(field));
            Assert.Equal(tree.GetDouble(field), read.GetDouble(field));
            Assert.Equal(tree.GetPayload(field)?.GetRawText(), read.GetPayload(field)?.GetRawText());
            Assert.Equal(tree.GetPayload(field)?.AsString(), read.GetPayload(field)?.AsString());
        }

        Assert.Equal(Written(type, tree.GetPayload("msg")!), Written(type, read.GetPayload("msg")!));
    }

    [Fact]
    public void An_escaped_lone_surrogate_and_escaped_base64_read_as_newtonsoft_reads_them()
    {
        IncomingMessage text = NewtonsoftSerializer.Instance.Parse(Encoding.UTF8.GetBytes("""{"op":"publish","msg":{"data":"a\ud800b"}}"""));
        IncomingMessage bytes = NewtonsoftSerializer.Instance.Parse(Encoding.UTF8.GetBytes("""{"op":"publish","msg":{"uuid":"AAF\/gP7\/"}}"""));

        // System.Text.Json will not hand over an escaped lone surrogate; Newtonsoft makes it U+FFFD.
        Assert.Equal("a\uFFFDb", text.GetPayload("msg")!.Deserialize<RosSharp.RosBridgeClient.MessageTypes.Std.String>().data);
        Assert.Equal(new byte[] { 0, 1, 127, 128, 254, 255 }, bytes.GetPayload("msg")!.Deserialize<M2.UniqueIdentifier.UUID>().uuid);
    }

    [Fact]
    public void A_megabyte_image_reads_back_byte_for_byte_and_as_its_token_tree_reads()
    {
        var image = new M2.Sensor.Image { height = 1024, width = 1024, step = 1024, encoding = "mono8", data = Enumerable.Range(0, 1024 * 1024).Select(i => (byte)(i * 31)).ToArray() };
        string envelope = "{\"op\":\"publish\",\"topic\":\"/image\",\"msg\":" + Encoding.UTF8.GetString(NewtonsoftSerializer.Instance.Serialize(image)) + "}";

        MessagePayload payload = NewtonsoftSerializer.Instance.Parse(Encoding.UTF8.GetBytes(envelope)).GetPayload("msg")!;
        M2.Sensor.Image read = payload.Deserialize<M2.Sensor.Image>();

        // Kept as bytes, not made a token tree: the way every strict envelope is read.
        Assert.Null(Assert.IsType<NewtonsoftPayload>(payload).Token);
        Assert.Equal(image.data, read.data);
        Assert.Equal(Written("image", TreeOf(envelope).GetPayload("msg")!), Encoding.UTF8.GetString(NewtonsoftSerializer.Instance.Serialize(read)));
    }

    [Fact]
    public void Numbers_read_from_the_bytes_are_the_numbers_newtonsoft_parses_to_the_last_bit()
    {
        var random = new Random(15);
        string[] literals = Enumerable.Range(0, 2000)
            .Select(i => i % 2 == 0
                ? BitConverter.Int64BitsToDouble(random.NextInt64() & 0x7FEF_FFFF_FFFF_FFFF).ToString("R", System.Globalization.CultureInfo.InvariantCulture)
                : ((float)(random.NextDouble() * Math.Pow(10, random.Next(-40, 39)))).ToString("R", System.Globalization.CultureInfo.InvariantCulture))
            .Concat(new[]
            {
                "0", "-0", "-0.0", "0.1", "5e-324", "4.9406564584124654E-324", "2.2250738585072014E-308", "1.7976931348623157e308", "1e400", "-1e400", "1e-400",
                "9223372036854775807", "-9223372036854775808", "9223372036854775808", "123456789012345678901234567890", "0.30000000000000004", "1E+2", "1e-0",
            })
            .ToArray();
        string envelope = "{\"op\":\"publish\",\"msg\":{\"ds\":[" + string.Join(",", literals) + "]}}";

        double[] read = NewtonsoftSerializer.Instance.Parse(Encoding.UTF8.GetBytes(envelope)).GetPayload("msg")!.Deserialize<SerializerValueTests.Numbers>().ds;
        double[] tree = TreeOf(envelope).GetPayload("msg")!.Deserialize<SerializerValueTests.Numbers>().ds;

        Assert.Equal(literals.Length, read.Length);
        Assert.Equal(tree.Select(BitConverter.DoubleToInt64Bits), read.Select(BitConverter.DoubleToInt64Bits));
    }

    [Theory]
    [InlineData("""{"op":"publish","msg":{"uuid":"AAF/gP7"}}""")]
    [InlineData("""{"op":"publish","msg":{"uuid":"AA=A"}}""")]
    [InlineData("""{"op":"publish","msg":{"uuid":"@@@@"}}""")]
    public void Base64_that_is_not_is_refused_as_before(string envelope)
    {
        MessagePayload payload = NewtonsoftSerializer.Instance.Parse(Encoding.UTF8.GetBytes(envelope)).GetPayload("msg")!;

        Assert.Throws<RosSerializationException>(() => TreeOf(envelope).GetPayload("msg")!.Deserialize<M2.UniqueIdentifier.UUID>());
        RosSerializationException e = Assert.Throws<RosSerializationException>(() => payload.Deserialize<M2.UniqueIdentifier.UUID>());
        Assert.Contains("not base64", e.Message, StringComparison.Ordinal);
    }

    // The envelope as the serializer read every envelope before: one token tree.
    private static IncomingMessage TreeOf(string envelope)
    {
        using var reader = new JsonTextReader(new StringReader(envelope)) { DateParseHandling = DateParseHandling.None, FloatParseHandling = FloatParseHandling.Double, MaxDepth = 256 };
        return new NewtonsoftIncomingMessage((JObject)JToken.ReadFrom(reader));
    }

    // What the payload reads as, written back; or why it was refused (a null string is), which
    // both readings must agree on too.
    private static string Written(string type, MessagePayload payload)
    {
        try
        {
            return Encoding.UTF8.GetString(NewtonsoftSerializer.Instance.Serialize(Read(type, payload)));
        }
        catch (RosSerializationException e)
        {
            return "refused: " + e.Message;
        }
    }

    private static Message Read(string type, MessagePayload payload)
    {
        return type switch
        {
            "uuid" => payload.Deserialize<M2.UniqueIdentifier.UUID>(),
            "string" => payload.Deserialize<RosSharp.RosBridgeClient.MessageTypes.Std.String>(),
            "numbers" => payload.Deserialize<SerializerValueTests.Numbers>(),
            "cloud" => payload.Deserialize<M2.Sensor.PointCloud2>(),
            "image" => payload.Deserialize<M2.Sensor.Image>(),
            _ => throw new ArgumentException(type, nameof(type)),
        };
    }
}

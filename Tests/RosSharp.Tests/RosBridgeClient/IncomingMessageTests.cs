namespace RosSharp.Tests.RosBridgeClient;

using System.Linq;
using System.Text;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;
using M = RosSharp.RosBridgeClient.MessageTypes;

/// <summary>
/// <see cref="ISerializer.Parse"/> and the <see cref="IncomingMessage"/> accessors: malformed
/// input is refused with a <see cref="RosSerializationException"/>, and every accessor answers
/// the same in both serializers, so the receive loop routes a message alike whichever is in use.
/// </summary>
[TestKind(Kind.Unit)]
public class IncomingMessageTests
{
    /// <summary>An envelope with a field of every JSON shape, and the values each accessor must give.</summary>
    private const string Envelope = """
        {"op":"publish","id":"abc","text":"héllo ✓ 日本語 🤖","empty":"","int":42,"negative":-9223372036854775808,"too_big":9223372036854775808,
         "fraction":2.5,"whole_fraction":3.0,"exponent":1e3,"yes":true,"no":false,"nothing":null,
         "object":{"data":"x"},"array":[1,2],"number_text":"7","bool_text":"true","one":1}
        """;

    public static TheoryData<string, byte[]> MalformedInputs()
    {
        var inputs = new[]
        {
            "", " ", "not json", "[]", "[{\"op\":\"publish\"}]", "null", "\"publish\"", "42", "true",
            "{\"op\":", "{\"op\":\"publish\"", "{\"op\":\"publish\"} trailing", "{\"op\":\"publish\"}{}",
        }.Select(Encoding.UTF8.GetBytes).ToList();
        inputs.Add(new byte[] { (byte)'{', (byte)'"', (byte)'o', (byte)'p', (byte)'"', (byte)':', (byte)'"', 0xFF, 0xFE, (byte)'"', (byte)'}' });
        inputs.Add(new byte[] { 0xC3 });

        var data = new TheoryData<string, byte[]>();
        foreach (string serializer in SerializerCases.Names)
        {
            foreach (byte[] input in inputs)
            {
                data.Add(serializer, input);
            }
        }

        return data;
    }

    [Theory]
    [MemberData(nameof(MalformedInputs))]
    public void Malformed_input_is_refused_with_a_serialization_exception(string serializer, byte[] input)
    {
        Assert.Throws<RosSerializationException>(() => SerializerCases.ByName(serializer).Parse(input));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void KindOf_names_the_json_kind_of_each_field(string serializer)
    {
        IncomingMessage message = Parse(serializer, Envelope);

        Assert.Equal(FieldKind.String, message.KindOf("text"));
        Assert.Equal(FieldKind.Number, message.KindOf("int"));
        Assert.Equal(FieldKind.Number, message.KindOf("fraction"));
        Assert.Equal(FieldKind.Boolean, message.KindOf("yes"));
        Assert.Equal(FieldKind.Boolean, message.KindOf("no"));
        Assert.Equal(FieldKind.Null, message.KindOf("nothing"));
        Assert.Equal(FieldKind.Object, message.KindOf("object"));
        Assert.Equal(FieldKind.Array, message.KindOf("array"));
        Assert.Equal(FieldKind.Missing, message.KindOf("absent"));
        Assert.Equal(FieldKind.Missing, message.KindOf("OP"));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void GetString_gives_only_string_fields(string serializer)
    {
        IncomingMessage message = Parse(serializer, Envelope);

        Assert.Equal("publish", message.Op);
        Assert.Equal("abc", message.Id);
        Assert.Equal("héllo ✓ 日本語 🤖", message.GetString("text"));
        Assert.Equal("", message.GetString("empty"));
        Assert.Equal("7", message.GetString("number_text"));
        Assert.Null(message.GetString("int"));
        Assert.Null(message.GetString("yes"));
        Assert.Null(message.GetString("nothing"));
        Assert.Null(message.GetString("object"));
        Assert.Null(message.GetString("absent"));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void GetInt64_gives_only_integer_literals_that_fit(string serializer)
    {
        IncomingMessage message = Parse(serializer, Envelope);

        Assert.Equal(42, message.GetInt64("int"));
        Assert.Equal(long.MinValue, message.GetInt64("negative"));
        Assert.Null(message.GetInt64("too_big"));
        Assert.Null(message.GetInt64("fraction"));
        Assert.Null(message.GetInt64("whole_fraction"));
        Assert.Null(message.GetInt64("exponent"));
        Assert.Null(message.GetInt64("number_text"));
        Assert.Null(message.GetInt64("yes"));
        Assert.Null(message.GetInt64("nothing"));
        Assert.Null(message.GetInt64("absent"));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void GetDouble_gives_any_number(string serializer)
    {
        IncomingMessage message = Parse(serializer, Envelope);

        Assert.Equal(42, message.GetDouble("int"));
        Assert.Equal(2.5, message.GetDouble("fraction"));
        Assert.Equal(1000, message.GetDouble("exponent"));
        Assert.Equal(9223372036854775808d, message.GetDouble("too_big"));
        Assert.Null(message.GetDouble("number_text"));
        Assert.Null(message.GetDouble("nothing"));
        Assert.Null(message.GetDouble("absent"));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void GetBoolean_gives_only_true_and_false(string serializer)
    {
        IncomingMessage message = Parse(serializer, Envelope);

        Assert.True(message.GetBoolean("yes"));
        Assert.False(message.GetBoolean("no"));
        Assert.Null(message.GetBoolean("bool_text"));
        Assert.Null(message.GetBoolean("one"));
        Assert.Null(message.GetBoolean("nothing"));
        Assert.Null(message.GetBoolean("absent"));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void GetPayload_gives_every_present_field_unconverted(string serializer)
    {
        IncomingMessage message = Parse(serializer, Envelope);

        MessagePayload obj = message.GetPayload("object")!;
        MessagePayload text = message.GetPayload("text")!;
        MessagePayload nothing = message.GetPayload("nothing")!;

        Assert.Null(message.GetPayload("absent"));
        Assert.Equal(FieldKind.Object, obj.Kind);
        Assert.Equal("""{"data":"x"}""", obj.GetRawText());
        Assert.Equal("x", obj.Deserialize<M.Std.String>().data);
        Assert.Null(obj.AsString());
        Assert.Equal(FieldKind.String, text.Kind);
        Assert.Equal("héllo ✓ 日本語 🤖", text.AsString());
        Assert.Equal(FieldKind.Null, nothing.Kind);
        Assert.Equal("null", nothing.GetRawText());
        Assert.Equal(FieldKind.Array, message.GetPayload("array")!.Kind);
        Assert.Equal("[1,2]", message.GetPayload("array")!.GetRawText());
        Assert.Equal(FieldKind.Number, message.GetPayload("int")!.Kind);
        Assert.Equal(FieldKind.Boolean, message.GetPayload("yes")!.Kind);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void A_payload_that_does_not_fit_the_type_is_refused_with_a_serialization_exception(string serializer)
    {
        IncomingMessage message = Parse(serializer, Envelope);

        Assert.Throws<RosSerializationException>(() => message.GetPayload("array")!.Deserialize<M.Std.String>());
        Assert.Throws<RosSerializationException>(() => message.GetPayload("text")!.Deserialize<M.Std.Int32>());
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void An_envelope_without_op_or_with_a_numeric_id_reads_them_as_null(string serializer)
    {
        IncomingMessage message = Parse(serializer, """{"id":7,"topic":"/t"}""");

        Assert.Null(message.Op);
        Assert.Null(message.Id);
        Assert.Equal("/t", message.GetString("topic"));
    }

    private static IncomingMessage Parse(string serializer, string json) => SerializerCases.ByName(serializer).Parse(Encoding.UTF8.GetBytes(json));
}

namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using Newtonsoft.Json;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeProtocol.Buffers;

// Strings are written by JsonStringLiteral so that both serializers escape them alike, and read
// only from JSON strings: Newtonsoft would otherwise turn a number into text, which
// System.Text.Json refuses.
internal sealed class StringConverter : JsonConverter
{
    public override bool CanConvert(Type objectType) => objectType == typeof(string);

    public override object? ReadJson(JsonReader reader, Type objectType, object? existingValue, JsonSerializer serializer) => reader.TokenType switch
    {
        JsonToken.String => (string?)reader.Value,
        JsonToken.Null => null,
        _ => throw StrictRead.Mistyped(reader, "a string"),
    };

    public override void WriteJson(JsonWriter writer, object? value, JsonSerializer serializer)
    {
        if (writer is Utf8BufferJsonWriter direct)
        {
            direct.WriteStringLiteral((string)value!);
        }
        else
        {
            writer.WriteRawValue(JsonStringLiteral.Quote((string)value!));
        }
    }
}

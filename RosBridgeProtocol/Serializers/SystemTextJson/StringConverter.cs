namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System;
using System.Text;
using System.Text.Json;
using System.Text.Json.Serialization;
using RosSharp.RosBridgeProtocol;

// Strings are written by JsonStringLiteral so that both serializers escape them alike.
internal sealed class StringConverter : JsonConverter<string>
{
    public override string? Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) =>
        reader.TokenType == JsonTokenType.String
            ? reader.GetString()
            : throw new JsonException($"Expected a string, found {reader.TokenType}.");

    // A short plain string (ids, names, most fields) is written from the stack: the same bytes as
    // its literal's text, without that text (every envelope has a few).
    private const int StackLimit = 128;

    public override void Write(Utf8JsonWriter writer, string value, JsonSerializerOptions options)
    {
        if (value.Length <= StackLimit && JsonStringLiteral.IsPlain(value))
        {
            Span<byte> literal = stackalloc byte[(StackLimit * 3) + 2];
            literal[0] = (byte)'"';
            int length = Encoding.UTF8.GetBytes(value, literal[1..]);
            literal[length + 1] = (byte)'"';
            writer.WriteRawValue(literal[..(length + 2)], skipInputValidation: true);
            return;
        }

        writer.WriteRawValue(JsonStringLiteral.Quote(value), skipInputValidation: true);
    }
}

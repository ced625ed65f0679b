namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System;
using System.Text.Json;
using System.Text.Json.Serialization;

// Strings are written by JsonStringLiteral so that both serializers escape them alike.
internal sealed class StringConverter : JsonConverter<string>
{
    public override string? Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) =>
        reader.TokenType == JsonTokenType.String
            ? reader.GetString()
            : throw new JsonException($"Expected a string, found {reader.TokenType}.");

    public override void Write(Utf8JsonWriter writer, string value, JsonSerializerOptions options) =>
        writer.WriteRawValue(JsonStringLiteral.Quote(value), skipInputValidation: true);
}

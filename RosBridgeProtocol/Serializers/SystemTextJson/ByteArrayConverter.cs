namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System;
using System.Collections.Generic;
using System.Text.Json;
using System.Text.Json.Serialization;

// rosbridge sends uint8[] as base64 but accepts, and older bridges send, a list of numbers.
internal sealed class ByteArrayConverter : JsonConverter<byte[]>
{
    public override byte[]? Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options)
    {
        switch (reader.TokenType)
        {
            case JsonTokenType.Null:
                return null;
            case JsonTokenType.String:
                return reader.GetBytesFromBase64();
            case JsonTokenType.StartArray:
                var bytes = new List<byte>();
                while (reader.Read() && reader.TokenType != JsonTokenType.EndArray)
                {
                    bytes.Add(reader.GetByte());
                }

                return bytes.ToArray();
            default:
                throw new JsonException($"Expected base64 text or a list of numbers for uint8[], found {reader.TokenType}.");
        }
    }

    public override void Write(Utf8JsonWriter writer, byte[] value, JsonSerializerOptions options) =>
        writer.WriteBase64StringValue(value);
}

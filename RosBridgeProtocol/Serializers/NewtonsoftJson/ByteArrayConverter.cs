namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Collections.Generic;
using Newtonsoft.Json;

// uint8[] from base64 text or a list of integers 0..255, as the System.Text.Json converter reads
// it; Newtonsoft alone lets an out-of-range number escape as an OverflowException. Writing is
// Newtonsoft's own base64, which is already the same.
internal sealed class ByteArrayConverter : JsonConverter
{
    public override bool CanWrite => false;

    public override bool CanConvert(Type objectType) => objectType == typeof(byte[]);

    public override object? ReadJson(JsonReader reader, Type objectType, object? existingValue, JsonSerializer serializer)
    {
        switch (reader.TokenType)
        {
            case JsonToken.Null:
                return null;
            case JsonToken.String:
                // A received payload's base64 straight from its UTF-8 bytes, not through a string.
                if (reader is Utf8PayloadReader payload && payload.TryReadBase64(out byte[]? bytes))
                {
                    return bytes;
                }

                try
                {
                    return Convert.FromBase64String((string)reader.Value!);
                }
                catch (FormatException e)
                {
                    throw new JsonSerializationException($"The text at '{reader.Path}' is not base64: {e.Message}", e);
                }

            case JsonToken.StartArray:
                var list = new List<byte>();
                while (reader.Read() && reader.TokenType != JsonToken.EndArray)
                {
                    if (reader.TokenType != JsonToken.Integer || reader.Value is not long number || number < byte.MinValue || number > byte.MaxValue)
                    {
                        throw StrictRead.Mistyped(reader, "an integer 0..255");
                    }

                    list.Add((byte)number);
                }

                return list.ToArray();
            default:
                throw StrictRead.Mistyped(reader, "base64 text or a list of numbers");
        }
    }

    public override void WriteJson(JsonWriter writer, object? value, JsonSerializer serializer) =>
        throw new NotSupportedException("Newtonsoft writes byte arrays itself.");
}

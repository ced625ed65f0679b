namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Globalization;
using System.Numerics;
using Newtonsoft.Json;

// Integers of every width, plain or nullable, read only from integer literals in range, as
// System.Text.Json reads them. Writing is Newtonsoft's own, which is already the same.
internal sealed class IntegerConverter : JsonConverter
{
    public override bool CanWrite => false;

    public override bool CanConvert(Type objectType)
    {
        Type type = Nullable.GetUnderlyingType(objectType) ?? objectType;
        return type == typeof(int) || type == typeof(uint) || type == typeof(long) || type == typeof(ulong)
            || type == typeof(short) || type == typeof(ushort) || type == typeof(sbyte) || type == typeof(byte);
    }

    public override object? ReadJson(JsonReader reader, Type objectType, object? existingValue, JsonSerializer serializer)
    {
        Type? underlying = Nullable.GetUnderlyingType(objectType);
        if (reader.TokenType == JsonToken.Null && underlying is not null)
        {
            return null;
        }

        if (reader.TokenType != JsonToken.Integer)
        {
            throw StrictRead.Mistyped(reader, "an integer");
        }

        try
        {
            // Integers beyond long arrive as BigInteger, which is not IConvertible; ulong is the only target they fit.
            return reader.Value is BigInteger big
                ? (object)(ulong)big
                : Convert.ChangeType(reader.Value, underlying ?? objectType, CultureInfo.InvariantCulture);
        }
        catch (OverflowException)
        {
            throw new JsonSerializationException($"The integer {reader.Value} at '{reader.Path}' does not fit {(underlying ?? objectType).Name}.");
        }
    }

    public override void WriteJson(JsonWriter writer, object? value, JsonSerializer serializer) =>
        throw new NotSupportedException("Newtonsoft writes integers itself.");
}

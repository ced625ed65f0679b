namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Globalization;
using System.Numerics;
using Newtonsoft.Json;
using RosSharp.RosBridgeProtocol.Buffers;

// float and double, plain or nullable. Writes the shortest round-trip form, as System.Text.Json
// does (Newtonsoft alone writes 5 as 5.0), and NaN and Infinity as null, as rosbridge does;
// reads null back as NaN.
internal sealed class FloatingPointConverter : JsonConverter
{
    public override bool CanConvert(Type objectType) =>
        objectType == typeof(double) || objectType == typeof(float) || objectType == typeof(double?) || objectType == typeof(float?);

    public override object? ReadJson(JsonReader reader, Type objectType, object? existingValue, JsonSerializer serializer)
    {
        bool single = objectType == typeof(float) || objectType == typeof(float?);
        switch (reader.TokenType)
        {
            case JsonToken.Null:
                return Nullable.GetUnderlyingType(objectType) is not null ? null : single ? (object)float.NaN : double.NaN;
            case JsonToken.Integer or JsonToken.Float:
                double value = reader.Value is BigInteger big ? (double)big : Convert.ToDouble(reader.Value, CultureInfo.InvariantCulture);
                return single ? (object)(float)value : value;
            default:
                throw StrictRead.Mistyped(reader, "a number");
        }
    }

    public override void WriteJson(JsonWriter writer, object? value, JsonSerializer serializer)
    {
        switch (value)
        {
            case double d:
                Write(writer, d, single: false);
                break;
            case float f:
                Write(writer, f, single: true);
                break;
            default:
                writer.WriteNull();
                break;
        }
    }

    /// <summary>
    /// Writes <paramref name="value"/> in its shortest round-trip form, as a <see cref="float"/>'s
    /// when <paramref name="single"/> (a float widened to double and back is the same float), or
    /// <c>null</c> when it is not finite.
    /// </summary>
    internal static void Write(JsonWriter writer, double value, bool single)
    {
        if (double.IsNaN(value) || double.IsInfinity(value))
        {
            writer.WriteNull();
        }
        else if (writer is Utf8BufferJsonWriter direct)
        {
            direct.WriteRoundTrip(value, single);
        }
        else
        {
            writer.WriteRawValue(single ? ((float)value).ToString("R", CultureInfo.InvariantCulture) : value.ToString("R", CultureInfo.InvariantCulture));
        }
    }
}

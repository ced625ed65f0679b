namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Globalization;
using System.Numerics;
using Newtonsoft.Json;
using RosSharp.RosBridgeProtocol.Buffers;

// float and double, plain or nullable. Writes the shortest round-trip form, as System.Text.Json
// does (Newtonsoft alone writes 5 as 5.0), and NaN and the infinities as the bare words NaN,
// Infinity and -Infinity that rosbridge's Python json reads (it refuses null in a float field and
// drops the message), or as null for a strict-JSON peer; reads null back as NaN.
internal sealed class FloatingPointConverter : JsonConverter
{
    private readonly bool nonFiniteAsNull;

    public FloatingPointConverter(bool nonFiniteAsNull) => this.nonFiniteAsNull = nonFiniteAsNull;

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
                Write(writer, d, single: false, nonFiniteAsNull);
                break;
            case float f:
                Write(writer, f, single: true, nonFiniteAsNull);
                break;
            default:
                writer.WriteNull();
                break;
        }
    }

    /// <summary>
    /// Writes <paramref name="value"/> in its shortest round-trip form, as a <see cref="float"/>'s
    /// when <paramref name="single"/> (a float widened to double and back is the same float); when
    /// it is not finite, as <c>NaN</c>, <c>Infinity</c> or <c>-Infinity</c>, or as <c>null</c>
    /// when <paramref name="nonFiniteAsNull"/>.
    /// </summary>
    internal static void Write(JsonWriter writer, double value, bool single, bool nonFiniteAsNull)
    {
        if (double.IsNaN(value) || double.IsInfinity(value))
        {
            if (nonFiniteAsNull)
            {
                writer.WriteNull();
            }
            else
            {
                // Raw: Newtonsoft's own WriteValue(double.NaN) would quote it or write 'NaN' by its
                // FloatFormatHandling setting; the bare word is what Python reads.
                writer.WriteRawValue(double.IsNaN(value) ? "NaN" : value > 0 ? "Infinity" : "-Infinity");
            }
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

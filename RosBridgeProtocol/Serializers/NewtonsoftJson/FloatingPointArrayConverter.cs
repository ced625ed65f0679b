namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using Newtonsoft.Json;

// float[] and double[] (ranges, intensities, covariances) written element by element as
// FloatingPointConverter writes each: the same text, without Newtonsoft boxing every element and
// looking up its converter. Reading is Newtonsoft's own, each element through FloatingPointConverter.
internal sealed class FloatingPointArrayConverter : JsonConverter
{
    private readonly bool nonFiniteAsNull;

    public FloatingPointArrayConverter(bool nonFiniteAsNull) => this.nonFiniteAsNull = nonFiniteAsNull;

    public override bool CanRead => false;

    public override bool CanConvert(Type objectType) => objectType == typeof(double[]) || objectType == typeof(float[]);

    public override object? ReadJson(JsonReader reader, Type objectType, object? existingValue, JsonSerializer serializer) =>
        throw new NotSupportedException("Newtonsoft reads arrays itself.");

    public override void WriteJson(JsonWriter writer, object? value, JsonSerializer serializer)
    {
        writer.WriteStartArray();
        if (value is double[] doubles)
        {
            foreach (double d in doubles)
            {
                FloatingPointConverter.Write(writer, d, single: false, nonFiniteAsNull);
            }
        }
        else
        {
            foreach (float f in (float[])value!)
            {
                FloatingPointConverter.Write(writer, f, single: true, nonFiniteAsNull);
            }
        }

        writer.WriteEndArray();
    }
}

namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System;
using System.Text.Json;
using System.Text.Json.Serialization;

// JSON has no NaN or Infinity. rosbridge reads Python's bare NaN, Infinity and -Infinity (its
// json module does) but refuses null in a float field, dropping the whole message; so these go out
// as the bare words, unless the serializer was made for a strict-JSON peer (then null, which is
// what rosbridge itself writes for them). A null read back is NaN.
internal sealed class DoubleConverter : JsonConverter<double>
{
    private readonly bool nonFiniteAsNull;

    public DoubleConverter(bool nonFiniteAsNull) => this.nonFiniteAsNull = nonFiniteAsNull;

    public override double Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) =>
        reader.TokenType == JsonTokenType.Null ? double.NaN : reader.GetDouble();

    public override void Write(Utf8JsonWriter writer, double value, JsonSerializerOptions options)
    {
        if (double.IsNaN(value) || double.IsInfinity(value))
        {
            NonFiniteLiterals.Write(writer, value, nonFiniteAsNull);
        }
        else
        {
            writer.WriteNumberValue(value);
        }
    }

    public override bool HandleNull => true;
}

namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Globalization;
using Newtonsoft.Json;

// Writes numbers exactly as System.Text.Json does (shortest round-trip form), so the two
// serializers produce the same bytes, and writes NaN and Infinity as null, as rosbridge does.
internal sealed class DoubleConverter : JsonConverter<double>
{
    public override double ReadJson(JsonReader reader, Type objectType, double existingValue, bool hasExistingValue, JsonSerializer serializer) =>
        reader.TokenType == JsonToken.Null ? double.NaN : Convert.ToDouble(reader.Value, CultureInfo.InvariantCulture);

    public override void WriteJson(JsonWriter writer, double value, JsonSerializer serializer)
    {
        if (double.IsNaN(value) || double.IsInfinity(value))
        {
            writer.WriteNull();
        }
        else
        {
            writer.WriteRawValue(value.ToString("R", CultureInfo.InvariantCulture));
        }
    }
}

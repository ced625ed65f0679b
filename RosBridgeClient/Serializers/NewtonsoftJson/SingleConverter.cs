namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Globalization;
using Newtonsoft.Json;

// See DoubleConverter: same bytes as System.Text.Json, null for non-finite values.
internal sealed class SingleConverter : JsonConverter<float>
{
    public override float ReadJson(JsonReader reader, Type objectType, float existingValue, bool hasExistingValue, JsonSerializer serializer) =>
        reader.TokenType == JsonToken.Null ? float.NaN : Convert.ToSingle(reader.Value, CultureInfo.InvariantCulture);

    public override void WriteJson(JsonWriter writer, float value, JsonSerializer serializer)
    {
        if (float.IsNaN(value) || float.IsInfinity(value))
        {
            writer.WriteNull();
        }
        else
        {
            writer.WriteRawValue(value.ToString("R", CultureInfo.InvariantCulture));
        }
    }
}

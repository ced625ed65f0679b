namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System;
using System.Text.Json;
using System.Text.Json.Serialization;

// JSON has no NaN or Infinity; rosbridge writes them as null, and so do we.
internal sealed class SingleConverter : JsonConverter<float>
{
    public override float Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options) =>
        reader.TokenType == JsonTokenType.Null ? float.NaN : reader.GetSingle();

    public override void Write(Utf8JsonWriter writer, float value, JsonSerializerOptions options)
    {
        if (float.IsNaN(value) || float.IsInfinity(value))
        {
            writer.WriteNullValue();
        }
        else
        {
            writer.WriteNumberValue(value);
        }
    }

    public override bool HandleNull => true;
}

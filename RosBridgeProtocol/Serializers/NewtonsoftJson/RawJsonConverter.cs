namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

internal sealed class RawJsonConverter : JsonConverter<RawJson>
{
    public override RawJson ReadJson(JsonReader reader, Type objectType, RawJson? existingValue, bool hasExistingValue, JsonSerializer serializer) =>
        new(JToken.ReadFrom(reader).ToString(Formatting.None));

    public override void WriteJson(JsonWriter writer, RawJson? value, JsonSerializer serializer)
    {
        if (value is null)
        {
            writer.WriteNull();
        }
        else
        {
            writer.WriteRawValue(value.Text);
        }
    }
}

namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using Newtonsoft.Json;

// bool read only from true and false, as System.Text.Json reads it (Newtonsoft alone takes 1 and "true").
internal sealed class BooleanConverter : JsonConverter
{
    public override bool CanWrite => false;

    public override bool CanConvert(Type objectType) => objectType == typeof(bool) || objectType == typeof(bool?);

    public override object? ReadJson(JsonReader reader, Type objectType, object? existingValue, JsonSerializer serializer) => reader.TokenType switch
    {
        JsonToken.Boolean => (bool)reader.Value!,
        JsonToken.Null when objectType == typeof(bool?) => null,
        _ => throw StrictRead.Mistyped(reader, "true or false"),
    };

    public override void WriteJson(JsonWriter writer, object? value, JsonSerializer serializer) =>
        throw new NotSupportedException("Newtonsoft writes booleans itself.");
}

namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Globalization;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;
using RosSharp.RosBridgeClient.Operations;

// As System.Text.Json's AuthTimeConverter: whole seconds out; seconds or either object form in.
internal sealed class AuthTimeConverter : JsonConverter<AuthTime>
{
    public override AuthTime? ReadJson(JsonReader reader, Type objectType, AuthTime? existingValue, bool hasExistingValue, JsonSerializer serializer)
    {
        switch (reader.TokenType)
        {
            case JsonToken.Integer:
                return new AuthTime { secs = Convert.ToInt64(reader.Value, CultureInfo.InvariantCulture) };
            case JsonToken.Float:
                try
                {
                    return AuthTime.FromSeconds(Convert.ToDouble(reader.Value, CultureInfo.InvariantCulture));
                }
                catch (FormatException e)
                {
                    throw new JsonSerializationException(e.Message, e);
                }

            case JsonToken.StartObject:
                JObject fields = JObject.Load(reader);
                return new AuthTime
                {
                    secs = (long?)(fields["secs"] ?? fields["sec"]) ?? 0,
                    nsecs = (long?)(fields["nsecs"] ?? fields["nanosec"]) ?? 0,
                };
            default:
                throw StrictRead.Mistyped(reader, "seconds or {secs, nsecs}");
        }
    }

    public override void WriteJson(JsonWriter writer, AuthTime? value, JsonSerializer serializer)
    {
        if (value is null)
        {
            writer.WriteNull();
        }
        else
        {
            writer.WriteValue(value.secs);
        }
    }
}

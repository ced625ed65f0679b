namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System;
using System.Text.Json;
using System.Text.Json.Serialization;
using RosSharp.RosBridgeClient.Operations;

// An auth time goes out as whole seconds (what rosbridge's rospy.Time(msg['t']) takes; an object
// breaks it) and comes in as seconds or either object form, which earlier clients sent.
internal sealed class AuthTimeConverter : JsonConverter<AuthTime>
{
    public override AuthTime Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options)
    {
        if (reader.TokenType == JsonTokenType.Number)
        {
            return reader.TryGetInt64(out long seconds) ? new AuthTime { secs = seconds } : FromSeconds(reader.GetDouble());
        }

        if (reader.TokenType != JsonTokenType.StartObject)
        {
            throw new JsonException("An auth time must be seconds or {secs, nsecs}.");
        }

        var time = new AuthTime();
        while (reader.Read() && reader.TokenType != JsonTokenType.EndObject)
        {
            string name = reader.GetString()!;
            reader.Read();
            switch (name)
            {
                case "secs" or "sec":
                    time.secs = reader.GetInt64();
                    break;
                case "nsecs" or "nanosec":
                    time.nsecs = reader.GetInt64();
                    break;
                default:
                    reader.Skip();
                    break;
            }
        }

        return time;
    }

    public override void Write(Utf8JsonWriter writer, AuthTime value, JsonSerializerOptions options) => writer.WriteNumberValue(value.secs);

    private static AuthTime FromSeconds(double seconds)
    {
        try
        {
            return AuthTime.FromSeconds(seconds);
        }
        catch (FormatException e)
        {
            throw new JsonException(e.Message, e);
        }
    }
}

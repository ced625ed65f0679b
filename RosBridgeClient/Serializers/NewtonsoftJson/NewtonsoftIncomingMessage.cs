namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

internal sealed class NewtonsoftIncomingMessage : IncomingMessage
{
    private readonly JObject root;

    public NewtonsoftIncomingMessage(JObject root)
    {
        this.root = root;
    }

    public override FieldKind KindOf(string field) =>
        root.TryGetValue(field, out JToken? value) ? NewtonsoftPayload.KindOf(value) : FieldKind.Missing;

    public override string? GetString(string field) =>
        root.TryGetValue(field, out JToken? value) && value.Type == JTokenType.String ? (string?)value : null;

    public override bool? GetBoolean(string field) =>
        root.TryGetValue(field, out JToken? value) && value.Type == JTokenType.Boolean ? (bool)value : null;

    public override long? GetInt64(string field)
    {
        if (!root.TryGetValue(field, out JToken? value))
        {
            return null;
        }

        if (value.Type == JTokenType.Integer && value is JValue { Value: long number })
        {
            return number;
        }

        if (value.Type == JTokenType.Float)
        {
            double d = (double)value;
            if (d == System.Math.Floor(d) && d >= long.MinValue && d <= long.MaxValue)
            {
                return (long)d;
            }
        }

        return null;
    }

    public override double? GetDouble(string field) =>
        root.TryGetValue(field, out JToken? value) && value.Type is JTokenType.Integer or JTokenType.Float ? (double)value : null;

    public override MessagePayload? GetPayload(string field) =>
        root.TryGetValue(field, out JToken? value) ? new NewtonsoftPayload(value) : null;

    public override string GetRawText() => root.ToString(Formatting.None);
}

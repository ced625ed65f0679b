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

    // An integer literal only (no fraction, no exponent), as System.Text.Json's TryGetInt64 reads
    // it; beyond long, Newtonsoft holds a BigInteger, which does not fit either.
    public override long? GetInt64(string field) =>
        root.TryGetValue(field, out JToken? value) && value is JValue { Type: JTokenType.Integer, Value: long number } ? number : null;

    public override double? GetDouble(string field) =>
        root.TryGetValue(field, out JToken? value) && value.Type is JTokenType.Integer or JTokenType.Float ? (double)value : null;

    public override MessagePayload? GetPayload(string field) =>
        root.TryGetValue(field, out JToken? value) ? new NewtonsoftPayload(value) : null;

    public override string GetRawText() => root.ToString(Formatting.None);
}

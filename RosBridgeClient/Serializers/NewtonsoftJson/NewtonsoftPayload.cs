namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

internal sealed class NewtonsoftPayload : MessagePayload
{
    private readonly JToken token;

    public NewtonsoftPayload(JToken token)
    {
        this.token = token;
    }

    public override FieldKind Kind => KindOf(token);

    public override T Deserialize<T>() => NewtonsoftSerializer.ToObject<T>(token);

    public override string GetRawText() => token.ToString(Formatting.None);

    public override string? AsString() => token.Type == JTokenType.String ? (string?)token : null;

    internal static FieldKind KindOf(JToken value) => value.Type switch
    {
        JTokenType.Null or JTokenType.Undefined => FieldKind.Null,
        JTokenType.String => FieldKind.String,
        JTokenType.Integer or JTokenType.Float => FieldKind.Number,
        JTokenType.Boolean => FieldKind.Boolean,
        JTokenType.Object => FieldKind.Object,
        JTokenType.Array => FieldKind.Array,
        _ => FieldKind.Missing,
    };
}

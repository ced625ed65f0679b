namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System.Text.Json;

internal sealed class MicrosoftPayload : MessagePayload
{
    private readonly JsonElement element;

    public MicrosoftPayload(JsonElement element)
    {
        this.element = element;
    }

    public override FieldKind Kind => KindOf(element);

    public override T Deserialize<T>() => MicrosoftSerializer.DeserializeElement<T>(element);

    public override string GetRawText() => element.GetRawText();

    public override string? AsString() => element.ValueKind == JsonValueKind.String ? element.GetString() : null;

    internal static FieldKind KindOf(JsonElement value) => value.ValueKind switch
    {
        JsonValueKind.Null => FieldKind.Null,
        JsonValueKind.String => FieldKind.String,
        JsonValueKind.Number => FieldKind.Number,
        JsonValueKind.True or JsonValueKind.False => FieldKind.Boolean,
        JsonValueKind.Object => FieldKind.Object,
        JsonValueKind.Array => FieldKind.Array,
        _ => FieldKind.Missing,
    };
}

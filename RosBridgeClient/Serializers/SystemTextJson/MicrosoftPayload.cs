namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System.Text.Json;

internal sealed class MicrosoftPayload : MessagePayload
{
    private readonly JsonElement element;
    private readonly MicrosoftIncomingMessage? owner;

    /// <param name="element">The value.</param>
    /// <param name="owner">The message whose document <paramref name="element"/> is in, held for readers that read it later.</param>
    public MicrosoftPayload(JsonElement element, MicrosoftIncomingMessage? owner = null)
    {
        this.element = element;
        this.owner = owner;
    }

    public override FieldKind Kind => KindOf(element);

    public override T Deserialize<T>() => MicrosoftSerializer.DeserializeElement<T>(element);

    public override string GetRawText() => element.GetRawText();

    public override string? AsString() => element.ValueKind == JsonValueKind.String ? element.GetString() : null;

    internal override void Retain() => owner?.Retain();

    internal override void Release() => owner?.Release();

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

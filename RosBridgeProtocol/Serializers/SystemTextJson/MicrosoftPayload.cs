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

    public override string? AsString() => element.ValueKind == JsonValueKind.String ? StringOf(element) : null;

    internal override void Retain() => owner?.Retain();

    internal override void Release() => owner?.Release();

    /// <summary>
    /// The text of a JSON string. An escaped lone surrogate, which System.Text.Json refuses to
    /// read as text (an exception that, thrown on the receive loop, ended the connection), is
    /// read as Newtonsoft.Json reads it, as U+FFFD, so both serializers see the same text.
    /// </summary>
    internal static string StringOf(JsonElement value)
    {
        try
        {
            return value.GetString()!;
        }
        catch (System.InvalidOperationException)
        {
            using var reader = new Newtonsoft.Json.JsonTextReader(new System.IO.StringReader(value.GetRawText())) { DateParseHandling = Newtonsoft.Json.DateParseHandling.None };
            return reader.ReadAsString()!;
        }
    }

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

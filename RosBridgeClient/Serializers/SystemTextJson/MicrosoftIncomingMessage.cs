namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System.Text.Json;

internal sealed class MicrosoftIncomingMessage : IncomingMessage
{
    private readonly JsonElement root;
    private readonly JsonDocument? document;

    public MicrosoftIncomingMessage(JsonElement root, JsonDocument? document = null)
    {
        this.root = root;
        this.document = document;
    }

    /// <summary>
    /// Gives the parsed document's pooled buffers back, for a reader that is done with the message
    /// and every element of it (the bridge, once a frame is dispatched): an undisposed document's
    /// rented metadata is never returned, so every parse rented a fresh one. Nothing of the message
    /// may be read afterwards.
    /// </summary>
    internal void Release() => document?.Dispose();

    public override FieldKind KindOf(string field) =>
        root.TryGetProperty(field, out JsonElement value) ? MicrosoftPayload.KindOf(value) : FieldKind.Missing;

    public override string? GetString(string field) =>
        root.TryGetProperty(field, out JsonElement value) && value.ValueKind == JsonValueKind.String ? value.GetString() : null;

    public override bool? GetBoolean(string field)
    {
        if (!root.TryGetProperty(field, out JsonElement value))
        {
            return null;
        }

        return value.ValueKind switch
        {
            JsonValueKind.True => true,
            JsonValueKind.False => false,
            _ => null,
        };
    }

    public override long? GetInt64(string field) =>
        root.TryGetProperty(field, out JsonElement value) && value.ValueKind == JsonValueKind.Number && value.TryGetInt64(out long number)
            ? number
            : null;

    public override double? GetDouble(string field) =>
        root.TryGetProperty(field, out JsonElement value) && value.ValueKind == JsonValueKind.Number ? value.GetDouble() : null;

    public override MessagePayload? GetPayload(string field) =>
        root.TryGetProperty(field, out JsonElement value) ? new MicrosoftPayload(value) : null;

    public override string GetRawText() => root.GetRawText();

    /// <summary>The field as parsed, over the received UTF-8 bytes (valid only while they are): the bridge relays a published <c>msg</c> from it without making text of it.</summary>
    internal bool TryGetElement(string field, out JsonElement value) => root.TryGetProperty(field, out value);
}

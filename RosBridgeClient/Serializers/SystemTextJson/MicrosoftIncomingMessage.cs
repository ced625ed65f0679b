namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System.Text.Json;
using System.Threading;

internal sealed class MicrosoftIncomingMessage : IncomingMessage
{
    private readonly JsonElement root;
    private readonly JsonDocument? document;

    // The parser's hold, then one per reader queued off the receive loop: the document is given
    // back when the last of them is done, never while one may still read it.
    private int holds = 1;

    public MicrosoftIncomingMessage(JsonElement root, JsonDocument? document = null)
    {
        this.root = root;
        this.document = document;
    }

    /// <inheritdoc />
    internal override void Retain() => Interlocked.Increment(ref holds);

    /// <summary>
    /// Gives one hold back; the last returns the parsed document's pooled buffers (the bridge,
    /// which reads a frame only while it dispatches it, holds nothing more than the parser's): an
    /// undisposed document's rented metadata is never returned, so every parse rented a fresh one.
    /// </summary>
    internal override void Release()
    {
        if (Interlocked.Decrement(ref holds) == 0)
        {
            document?.Dispose();
        }
    }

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
        root.TryGetProperty(field, out JsonElement value) ? new MicrosoftPayload(value, this) : null;

    public override string GetRawText() => root.GetRawText();

    /// <summary>The field as parsed, over the received UTF-8 bytes (valid only while they are): the bridge relays a published <c>msg</c> from it without making text of it.</summary>
    internal bool TryGetElement(string field, out JsonElement value) => root.TryGetProperty(field, out value);
}

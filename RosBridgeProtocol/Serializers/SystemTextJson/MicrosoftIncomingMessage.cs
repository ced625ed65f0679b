namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System.Text.Json;
using System.Threading;

internal sealed class MicrosoftIncomingMessage : IncomingMessage
{
    private readonly JsonElement root;
    private readonly JsonDocument document;

    // The parser's hold, then one per reader queued off the receive loop: the document is given
    // back when the last of them is done, never while one may still read it.
    private int holds = 1;

    private readonly byte[]? rented;

    /// <summary>A message of <paramref name="document"/>, parsed for it alone, which it disposes once the last hold is given back.</summary>
    /// <param name="document">The parsed message.</param>
    /// <param name="rented">The pooled array the document was parsed over, returned with it; <c>null</c> when the bytes are not pooled.</param>
    /// <param name="nonFiniteLiterals">Whether the text held Python's bare NaN or Infinity, parsed as <c>null</c> and <c>1e999</c>.</param>
    public MicrosoftIncomingMessage(JsonDocument document, byte[]? rented = null, bool nonFiniteLiterals = false)
    {
        root = document.RootElement;
        this.document = document;
        this.rented = rented;
        NonFiniteLiterals = nonFiniteLiterals;
    }

    /// <summary>
    /// Whether the text held Python's bare <c>NaN</c>, <c>Infinity</c> or <c>-Infinity</c>: then a
    /// <c>null</c> in it may be a NaN (see <see cref="SystemTextJson.NonFiniteLiterals"/>).
    /// </summary>
    public bool NonFiniteLiterals { get; }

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
            document.Dispose();
            if (rented is not null)
            {
                System.Buffers.ArrayPool<byte>.Shared.Return(rented);
            }
        }
    }

    public override FieldKind KindOf(string field) =>
        root.TryGetProperty(field, out JsonElement value) ? MicrosoftPayload.KindOf(value) : FieldKind.Missing;

    public override string? GetString(string field) =>
        root.TryGetProperty(field, out JsonElement value) && value.ValueKind == JsonValueKind.String ? MicrosoftPayload.StringOf(value) : null;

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

    /// <summary>
    /// The string's bytes as received when it has no escapes; unescaped straight to UTF-8 when it
    /// has (no string between). An escaped lone surrogate (a slice that a sender cut between the
    /// halves of a pair) is read as <see cref="MicrosoftPayload.StringOf"/> reads it.
    /// </summary>
    internal override byte[]? GetUtf8Slice(string field)
    {
        if (!root.TryGetProperty(field, out JsonElement value) || value.ValueKind != JsonValueKind.String)
        {
            return null;
        }

        try
        {
            return Utf8Of(value);
        }
        catch (System.InvalidOperationException)
        {
            return System.Text.Encoding.UTF8.GetBytes(MicrosoftPayload.StringOf(value));
        }
    }

    private static byte[] Utf8Of(JsonElement value)
    {
#if NET9_0_OR_GREATER
        var reader = new Utf8JsonReader(System.Runtime.InteropServices.JsonMarshal.GetRawUtf8Value(value));
        reader.Read();
        if (!reader.ValueIsEscaped)
        {
            return reader.ValueSpan.ToArray();
        }

        // Unescaped, a string is never longer than its escaped form.
        byte[] unescaped = new byte[reader.ValueSpan.Length];
        int length = reader.CopyString(unescaped);
        System.Array.Resize(ref unescaped, length);
        return unescaped;
#else
        return System.Text.Encoding.UTF8.GetBytes(value.GetString()!);
#endif
    }

    /// <summary>The field as parsed, over the received UTF-8 bytes (valid only while they are): the bridge relays a published <c>msg</c> from it without making text of it.</summary>
    internal bool TryGetElement(string field, out JsonElement value) => root.TryGetProperty(field, out value);
}

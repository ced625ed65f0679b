namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Buffers.Text;
using System.Text;
using System.Text.Json;
using Newtonsoft.Json;

/// <summary>
/// Newtonsoft's reader over the UTF-8 bytes of one received value, tokenized by System.Text.Json:
/// the same tokens, of the same types, as the token tree that was read before (numbers as
/// <see cref="NewtonsoftNumber"/> makes them), without Newtonsoft scanning the text character by
/// character. A string becomes text only when asked for: a <c>uint8[]</c>'s base64 is decoded
/// from the bytes (<see cref="TryReadBase64"/>), never held as a 1.4-million-character string.
/// </summary>
internal sealed class Utf8PayloadReader : JsonReader
{
    private readonly ReadOnlyMemory<byte> utf8;
    private JsonReaderState state = new(new JsonReaderOptions { MaxDepth = 256 });
    private int consumed;

    // The current string token, unescaped in the bytes, while its text is not made.
    private int stringStart = -1;
    private int stringLength;
    private string? text;

    /// <param name="utf8">One JSON value, already checked as JSON and as UTF-8.</param>
    public Utf8PayloadReader(ReadOnlyMemory<byte> utf8)
    {
        this.utf8 = utf8;
    }

    /// <inheritdoc />
    public override object? Value => stringStart >= 0 ? text ??= Encoding.UTF8.GetString(utf8.Span.Slice(stringStart, stringLength)) : base.Value;

    /// <inheritdoc />
    public override Type? ValueType => stringStart >= 0 ? typeof(string) : base.ValueType;

    /// <inheritdoc />
    public override bool Read()
    {
        stringStart = -1;
        text = null;
        var reader = new Utf8JsonReader(utf8.Span.Slice(consumed), isFinalBlock: true, state);
        if (!Next(ref reader))
        {
            SetToken(JsonToken.None);
            return false;
        }

        switch (reader.TokenType)
        {
            case JsonTokenType.StartObject:
                SetToken(JsonToken.StartObject);
                break;
            case JsonTokenType.EndObject:
                SetToken(JsonToken.EndObject);
                break;
            case JsonTokenType.StartArray:
                SetToken(JsonToken.StartArray);
                break;
            case JsonTokenType.EndArray:
                SetToken(JsonToken.EndArray);
                break;
            case JsonTokenType.PropertyName:
                SetToken(JsonToken.PropertyName, Text(ref reader));
                break;
            case JsonTokenType.String when !reader.ValueIsEscaped:
                stringStart = consumed + checked((int)reader.TokenStartIndex) + 1;
                stringLength = reader.ValueSpan.Length;
                SetToken(JsonToken.String, null);
                break;
            case JsonTokenType.String:
                SetToken(JsonToken.String, Text(ref reader));
                break;
            case JsonTokenType.Number:
                object number = NewtonsoftNumber.Read(reader.ValueSpan);
                SetToken(number is double ? JsonToken.Float : JsonToken.Integer, number);
                break;
            case JsonTokenType.True or JsonTokenType.False:
                SetToken(JsonToken.Boolean, reader.GetBoolean());
                break;
            default:
                SetToken(JsonToken.Null);
                break;
        }

        consumed += checked((int)reader.BytesConsumed);
        state = reader.CurrentState;
        return true;
    }

    /// <summary>
    /// The current string token's base64, decoded from its bytes; <c>false</c> when it is not
    /// plain padded base64 there (escaped, or with whitespace), for the caller to decode its text as before.
    /// </summary>
    public bool TryReadBase64(out byte[]? bytes)
    {
        bytes = null;
        if (stringStart < 0 || stringLength % 4 != 0)
        {
            return false;
        }

        ReadOnlySpan<byte> base64 = utf8.Span.Slice(stringStart, stringLength);
        int padding = base64.Length == 0 ? 0 : base64[^1] != '=' ? 0 : base64[^2] == '=' ? 2 : 1;
        var decoded = new byte[base64.Length / 4 * 3 - padding];
        if (Base64.DecodeFromUtf8(base64, decoded, out int used, out int written) != System.Buffers.OperationStatus.Done || used != base64.Length || written != decoded.Length)
        {
            return false;
        }

        bytes = decoded;
        return true;
    }

    // The payload was checked as JSON when the envelope was scanned; should this reader still
    // refuse it, Newtonsoft's own reader has the last word, as for text (below).
    private static bool Next(ref Utf8JsonReader reader)
    {
        try
        {
            return reader.Read();
        }
        catch (System.Text.Json.JsonException e)
        {
            throw new NotThisReaderException(e);
        }
    }

    // Text that System.Text.Json will not hand over (an escaped lone surrogate, which Newtonsoft
    // keeps) sends the whole value back to Newtonsoft's own reader.
    private static string Text(ref Utf8JsonReader reader)
    {
        try
        {
            return reader.GetString()!;
        }
        catch (InvalidOperationException e)
        {
            throw new NotThisReaderException(e);
        }
    }
}

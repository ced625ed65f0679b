namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Collections.Generic;
using System.Text.Json;
using Newtonsoft.Json.Linq;

/// <summary>
/// The top level of a received envelope, found by System.Text.Json's reader over the UTF-8 frame:
/// each field's scalar as the token Newtonsoft would have made of it, each object or array as
/// the span of bytes it takes, checked as JSON but not read into anything. What this reader
/// refuses (Python's bare NaN, a byte order mark, JSON nested deeper than <see cref="Depth"/>)
/// is left to Newtonsoft's own reader, so both ways accept and refuse the same envelopes.
/// </summary>
internal static class EnvelopeScan
{
    // Below Newtonsoft's MaxDepth of 256: what is this deep goes the token-tree way, which says where it fails.
    private const int Depth = 250;

    /// <summary>The fields of <paramref name="frame"/> (valid UTF-8), or <c>null</c> when this reader cannot tell them.</summary>
    public static Dictionary<string, NewtonsoftPayload>? TryRead(ReadOnlyMemory<byte> frame)
    {
        try
        {
            return Read(frame);
        }
        catch (Exception e) when (e is JsonException or InvalidOperationException or FormatException)
        {
            // Not strict JSON, or text System.Text.Json will not hand over (an escaped lone surrogate).
            return null;
        }
    }

    private static Dictionary<string, NewtonsoftPayload>? Read(ReadOnlyMemory<byte> frame)
    {
        var reader = new Utf8JsonReader(frame.Span, new JsonReaderOptions { MaxDepth = Depth });
        if (!reader.Read() || reader.TokenType != JsonTokenType.StartObject)
        {
            return null;
        }

        var fields = new Dictionary<string, NewtonsoftPayload>(StringComparer.Ordinal);
        while (reader.Read() && reader.TokenType == JsonTokenType.PropertyName)
        {
            string name = reader.GetString()!;
            reader.Read();
            NewtonsoftPayload value;
            if (reader.TokenType is JsonTokenType.StartObject or JsonTokenType.StartArray)
            {
                FieldKind kind = reader.TokenType == JsonTokenType.StartObject ? FieldKind.Object : FieldKind.Array;
                int start = checked((int)reader.TokenStartIndex);
                reader.Skip();
                value = new NewtonsoftPayload(frame.Slice(start, checked((int)reader.BytesConsumed) - start), kind);
            }
            else
            {
                value = new NewtonsoftPayload(Scalar(ref reader));
            }

            // A repeated name: the last one counts, as in Newtonsoft's JObject.
            fields[name] = value;
        }

        // Whatever follows the object (only whitespace may) makes the reader throw.
        if (reader.TokenType != JsonTokenType.EndObject || reader.Read())
        {
            return null;
        }

        return fields;
    }

    // The token Newtonsoft's reader makes of the value.
    private static JValue Scalar(ref Utf8JsonReader reader)
    {
        switch (reader.TokenType)
        {
            case JsonTokenType.String:
                return new JValue(reader.GetString());
            case JsonTokenType.True or JsonTokenType.False:
                return new JValue(reader.GetBoolean());
            case JsonTokenType.Null:
                return JValue.CreateNull();
            case JsonTokenType.Number:
                return new JValue(NewtonsoftNumber.Read(reader.ValueSpan));
            default:
                throw new JsonException($"Unexpected {reader.TokenType}.");
        }
    }
}

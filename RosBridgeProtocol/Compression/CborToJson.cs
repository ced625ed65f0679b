namespace RosSharp.RosBridgeProtocol.Compression;

using System;
using System.Formats.Cbor;
using System.IO;
using System.Text.Json;
using RosSharp.RosBridgeProtocol.Buffers;

/// <summary>
/// Turns one CBOR frame from rosbridge (<c>compression: "cbor"</c> or <c>"cbor-raw"</c>) into the
/// JSON text the same message has without compression, so the serializers and every consumer
/// downstream see one format. rosbridge's mapping (<c>internal/cbor_conversion.py</c>) is undone:
/// a byte string (<c>uint8[]</c>, <c>char[]</c>, the raw bytes of <c>cbor-raw</c>) becomes base64,
/// as rosbridge writes <c>uint8[]</c> in JSON; an RFC 8746 typed array (tags 64–87) becomes a list
/// of numbers, except the <c>uint8</c> arrays (tags 64 and 68), which are base64 like a byte string;
/// NaN and ±Infinity become <c>null</c>, as in rosbridge's JSON.
/// </summary>
public static class CborToJson
{
    // As deep as the serializers read JSON: deeper nesting is refused, not recursed into.
    private const int MaxDepth = 256;

    /// <summary>
    /// Whether <paramref name="frame"/> is a CBOR map rather than JSON text. rosbridge's text is a
    /// JSON object, which begins with <c>{</c> (perhaps after whitespace); a CBOR map begins with a
    /// byte of major type 5 (0xA0–0xBF), which no JSON text can start with.
    /// </summary>
    public static bool IsCborMap(ReadOnlySpan<byte> frame) => frame.Length > 0 && frame[0] >= 0xA0 && frame[0] <= 0xBF;

    /// <summary>The JSON text (UTF-8) of one CBOR data item.</summary>
    /// <exception cref="FormatException">The bytes are not one well-formed CBOR item that JSON can express.</exception>
    internal static byte[] Convert(ReadOnlyMemory<byte> cbor)
    {
        using var output = new MemoryStream(cbor.Length * 2);
        using (var writer = new Utf8JsonWriter(output, new JsonWriterOptions { SkipValidation = false, Encoder = System.Text.Encodings.Web.JavaScriptEncoder.UnsafeRelaxedJsonEscaping }))
        {
            Walk(cbor, writer);
        }

        return output.ToArray();
    }

    /// <summary>
    /// Checks that <paramref name="cbor"/> is what <see cref="Convert"/> takes, without writing
    /// anything: the same walk, so a frame the direct decoder reads is one the JSON route would
    /// have read, and a frame it would have refused is refused up front, whole.
    /// </summary>
    /// <exception cref="FormatException">The bytes are not one well-formed CBOR item that JSON can express.</exception>
    internal static void Check(ReadOnlyMemory<byte> cbor) => Walk(cbor, null);

    private static void Walk(ReadOnlyMemory<byte> cbor, Utf8JsonWriter? writer)
    {
        try
        {
            // Lax: rosbridge's encoders (python cbor, cbor2) write canonical-enough CBOR, but a
            // reader should not refuse a message over key order or integer width.
            var reader = new CborReader(cbor, CborConformanceMode.Lax);
            WriteItem(reader, writer, 0);
            if (reader.BytesRemaining != 0)
            {
                throw new FormatException($"{reader.BytesRemaining} bytes follow the CBOR item.");
            }
        }
        catch (CborContentException e)
        {
            throw new FormatException("Malformed CBOR: " + e.Message, e);
        }
        catch (InvalidOperationException e)
        {
            throw new FormatException("Malformed CBOR: " + e.Message, e);
        }
    }

    private static void WriteItem(CborReader reader, Utf8JsonWriter? writer, int depth)
    {
        if (depth > MaxDepth)
        {
            throw new FormatException($"The CBOR item is nested deeper than {MaxDepth} levels.");
        }

        switch (reader.PeekState())
        {
            case CborReaderState.StartMap:
                reader.ReadStartMap();
                writer?.WriteStartObject();
                while (reader.PeekState() != CborReaderState.EndMap)
                {
                    if (reader.PeekState() != CborReaderState.TextString)
                    {
                        throw new FormatException("A CBOR map key is not a text string; JSON cannot express it.");
                    }

                    if (writer is null)
                    {
                        CheckText(reader);
                    }
                    else
                    {
                        writer.WritePropertyName(reader.ReadTextString());
                    }

                    WriteItem(reader, writer, depth + 1);
                }

                reader.ReadEndMap();
                writer?.WriteEndObject();
                break;
            case CborReaderState.StartArray:
                reader.ReadStartArray();
                writer?.WriteStartArray();
                while (reader.PeekState() != CborReaderState.EndArray)
                {
                    WriteItem(reader, writer, depth + 1);
                }

                reader.ReadEndArray();
                writer?.WriteEndArray();
                break;
            case CborReaderState.UnsignedInteger:
                ulong unsigned = reader.ReadUInt64();
                writer?.WriteNumberValue(unsigned);
                break;
            case CborReaderState.NegativeInteger:
                ulong encoded = reader.ReadCborNegativeIntegerRepresentation();
                if (writer is not null)
                {
                    // Below long.MinValue: no ROS integer type holds it, JSON can only approximate it.
                    if (encoded > long.MaxValue)
                    {
                        writer.WriteNumberValue(-1.0 - encoded);
                    }
                    else
                    {
                        writer.WriteNumberValue(-1L - (long)encoded);
                    }
                }

                break;
            case CborReaderState.HalfPrecisionFloat:
            case CborReaderState.SinglePrecisionFloat:
                float single = reader.ReadSingle();
                if (writer is not null)
                {
                    WriteFloat(writer, single);
                }

                break;
            case CborReaderState.DoublePrecisionFloat:
                double value = reader.ReadDouble();
                if (writer is not null)
                {
                    WriteFloat(writer, value);
                }

                break;
            case CborReaderState.TextString:
                if (writer is null)
                {
                    CheckText(reader);
                }
                else
                {
                    writer.WriteStringValue(reader.ReadTextString());
                }

                break;
            case CborReaderState.StartIndefiniteLengthTextString:
                string chunked = reader.ReadTextString();
                writer?.WriteStringValue(chunked);
                break;
            case CborReaderState.ByteString:
                // Without a copy: an image's pixels go straight from the frame into base64.
                ReadOnlyMemory<byte> bytes = reader.ReadDefiniteLengthByteString();
                writer?.WriteBase64StringValue(bytes.Span);
                break;
            case CborReaderState.StartIndefiniteLengthByteString:
                byte[] joined = reader.ReadByteString();
                writer?.WriteBase64StringValue(joined);
                break;
            case CborReaderState.Boolean:
                bool flag = reader.ReadBoolean();
                writer?.WriteBooleanValue(flag);
                break;
            case CborReaderState.Null:
                reader.ReadNull();
                writer?.WriteNullValue();
                break;
            case CborReaderState.SimpleValue:
                // undefined (23) and unassigned simple values: JSON's nearest is null.
                reader.ReadSimpleValue();
                writer?.WriteNullValue();
                break;
            case CborReaderState.Tag:
                WriteTagged(reader, writer, depth);
                break;
            default:
                throw new FormatException($"CBOR item of kind {reader.PeekState()} has no JSON form.");
        }
    }

    // What ReadTextString refuses, checked without making the string.
    private static void CheckText(CborReader reader)
    {
        if (!Utf8Text.IsValid(reader.ReadDefiniteLengthTextStringBytes().Span))
        {
            throw new FormatException("Malformed CBOR: a text string is not valid UTF-8.");
        }
    }

    private static void WriteFloat(Utf8JsonWriter writer, double value)
    {
        if (double.IsNaN(value) || double.IsInfinity(value))
        {
            writer.WriteNullValue();
        }
        else
        {
            writer.WriteNumberValue(value);
        }
    }

    private static void WriteFloat(Utf8JsonWriter writer, float value)
    {
        if (float.IsNaN(value) || float.IsInfinity(value))
        {
            writer.WriteNullValue();
        }
        else
        {
            // As float, so 0.1f is written 0.1, not 0.10000000149011612.
            writer.WriteNumberValue(value);
        }
    }

    private static void WriteTagged(CborReader reader, Utf8JsonWriter? writer, int depth)
    {
        CborTag tag = reader.ReadTag();
        ulong number = (ulong)tag;
        if (!TypedArray.IsTypedArrayTag(number))
        {
            // Other tags (dates, bignums, self-describe) annotate a value JSON already has a form for.
            WriteItem(reader, writer, depth + 1);
            return;
        }

        if (reader.PeekState() is not (CborReaderState.ByteString or CborReaderState.StartIndefiniteLengthByteString))
        {
            throw new FormatException($"CBOR typed array tag {number} does not hold a byte string.");
        }

        ReadOnlyMemory<byte> bytes = reader.PeekState() == CborReaderState.ByteString ? reader.ReadDefiniteLengthByteString() : reader.ReadByteString();
        if (TypedArray.IsByteTag(number))
        {
            // uint8 arrays: rosbridge's JSON form of uint8[] is base64.
            writer?.WriteBase64StringValue(bytes.Span);
            return;
        }

        TypedArray layout = TypedArray.Of(number);
        int count = layout.CountOf(bytes.Length, number);
        if (writer is null)
        {
            return;
        }

        writer.WriteStartArray();
        ReadOnlySpan<byte> span = bytes.Span;
        for (int i = 0; i < count; i++)
        {
            ReadOnlySpan<byte> e = span.Slice(i * layout.Size, layout.Size);
            switch (layout.Kind)
            {
                case TypedArrayKind.Unsigned:
                    writer.WriteNumberValue(layout.ReadUnsigned(e));
                    break;
                case TypedArrayKind.Signed:
                    writer.WriteNumberValue(layout.ReadSigned(e));
                    break;
                default:
                    if (layout.Size == 8)
                    {
                        WriteFloat(writer, layout.ReadDouble(e));
                    }
                    else
                    {
                        WriteFloat(writer, layout.ReadSingle(e));
                    }

                    break;
            }
        }

        writer.WriteEndArray();
    }
}

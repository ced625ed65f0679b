namespace RosSharp.RosBridgeClient.Compression;

using System;
using System.Buffers.Binary;
using System.Formats.Cbor;
using System.IO;
using System.Text.Json;

/// <summary>
/// Turns one CBOR frame from rosbridge (<c>compression: "cbor"</c> or <c>"cbor-raw"</c>) into the
/// JSON text the same message has without compression, so the serializers and every consumer
/// downstream see one format. rosbridge's mapping (<c>internal/cbor_conversion.py</c>) is undone:
/// a byte string (<c>uint8[]</c>, <c>char[]</c>, the raw bytes of <c>cbor-raw</c>) becomes base64,
/// as rosbridge writes <c>uint8[]</c> in JSON; an RFC 8746 typed array (tags 64–87) becomes a list
/// of numbers, except the <c>uint8</c> arrays (tags 64 and 68), which are base64 like a byte string;
/// NaN and ±Infinity become <c>null</c>, as in rosbridge's JSON.
/// </summary>
internal static class CborToJson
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
    public static byte[] Convert(ReadOnlyMemory<byte> cbor)
    {
        try
        {
            // Lax: rosbridge's encoders (python cbor, cbor2) write canonical-enough CBOR, but a
            // reader should not refuse a message over key order or integer width.
            var reader = new CborReader(cbor, CborConformanceMode.Lax);
            using var output = new MemoryStream(cbor.Length * 2);
            using (var writer = new Utf8JsonWriter(output, new JsonWriterOptions { SkipValidation = false, Encoder = System.Text.Encodings.Web.JavaScriptEncoder.UnsafeRelaxedJsonEscaping }))
            {
                WriteItem(reader, writer, 0);
            }

            if (reader.BytesRemaining != 0)
            {
                throw new FormatException($"{reader.BytesRemaining} bytes follow the CBOR item.");
            }

            return output.ToArray();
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

    private static void WriteItem(CborReader reader, Utf8JsonWriter writer, int depth)
    {
        if (depth > MaxDepth)
        {
            throw new FormatException($"The CBOR item is nested deeper than {MaxDepth} levels.");
        }

        switch (reader.PeekState())
        {
            case CborReaderState.StartMap:
                reader.ReadStartMap();
                writer.WriteStartObject();
                while (reader.PeekState() != CborReaderState.EndMap)
                {
                    if (reader.PeekState() != CborReaderState.TextString)
                    {
                        throw new FormatException("A CBOR map key is not a text string; JSON cannot express it.");
                    }

                    writer.WritePropertyName(reader.ReadTextString());
                    WriteItem(reader, writer, depth + 1);
                }

                reader.ReadEndMap();
                writer.WriteEndObject();
                break;
            case CborReaderState.StartArray:
                reader.ReadStartArray();
                writer.WriteStartArray();
                while (reader.PeekState() != CborReaderState.EndArray)
                {
                    WriteItem(reader, writer, depth + 1);
                }

                reader.ReadEndArray();
                writer.WriteEndArray();
                break;
            case CborReaderState.UnsignedInteger:
                writer.WriteNumberValue(reader.ReadUInt64());
                break;
            case CborReaderState.NegativeInteger:
                ulong encoded = reader.ReadCborNegativeIntegerRepresentation();
                if (encoded > long.MaxValue)
                {
                    // Below long.MinValue: no ROS integer type holds it, JSON can only approximate it.
                    writer.WriteNumberValue(-1.0 - encoded);
                }
                else
                {
                    writer.WriteNumberValue(-1L - (long)encoded);
                }

                break;
            case CborReaderState.HalfPrecisionFloat:
            case CborReaderState.SinglePrecisionFloat:
                WriteFloat(writer, reader.ReadSingle());
                break;
            case CborReaderState.DoublePrecisionFloat:
                WriteFloat(writer, reader.ReadDouble());
                break;
            case CborReaderState.TextString:
                writer.WriteStringValue(reader.ReadTextString());
                break;
            case CborReaderState.StartIndefiniteLengthTextString:
                writer.WriteStringValue(reader.ReadTextString());
                break;
            case CborReaderState.ByteString:
                // Without a copy: an image's pixels go straight from the frame into base64.
                writer.WriteBase64StringValue(reader.ReadDefiniteLengthByteString().Span);
                break;
            case CborReaderState.StartIndefiniteLengthByteString:
                writer.WriteBase64StringValue(reader.ReadByteString());
                break;
            case CborReaderState.Boolean:
                writer.WriteBooleanValue(reader.ReadBoolean());
                break;
            case CborReaderState.Null:
                reader.ReadNull();
                writer.WriteNullValue();
                break;
            case CborReaderState.SimpleValue:
                // undefined (23) and unassigned simple values: JSON's nearest is null.
                reader.ReadSimpleValue();
                writer.WriteNullValue();
                break;
            case CborReaderState.Tag:
                WriteTagged(reader, writer, depth);
                break;
            default:
                throw new FormatException($"CBOR item of kind {reader.PeekState()} has no JSON form.");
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

    private static void WriteTagged(CborReader reader, Utf8JsonWriter writer, int depth)
    {
        CborTag tag = reader.ReadTag();
        ulong number = (ulong)tag;
        if (number < 64 || number > 87)
        {
            // Other tags (dates, bignums, self-describe) annotate a value JSON already has a form for.
            WriteItem(reader, writer, depth + 1);
            return;
        }

        if (reader.PeekState() is not (CborReaderState.ByteString or CborReaderState.StartIndefiniteLengthByteString))
        {
            throw new FormatException($"CBOR typed array tag {number} does not hold a byte string.");
        }

        byte[] bytes = reader.ReadByteString();
        if (number is 64 or 68)
        {
            // uint8 arrays: rosbridge's JSON form of uint8[] is base64.
            writer.WriteBase64StringValue(bytes);
            return;
        }

        TypedArray layout = TypedArray.Of(number);
        if (bytes.Length % layout.Size != 0)
        {
            throw new FormatException($"CBOR typed array tag {number} holds {bytes.Length} bytes, not a whole number of {layout.Size}-byte elements.");
        }

        writer.WriteStartArray();
        for (int offset = 0; offset < bytes.Length; offset += layout.Size)
        {
            WriteElement(writer, layout, bytes.AsSpan(offset, layout.Size));
        }

        writer.WriteEndArray();
    }

    private static void WriteElement(Utf8JsonWriter writer, TypedArray layout, ReadOnlySpan<byte> e)
    {
        bool little = layout.LittleEndian;
        switch (layout.Kind)
        {
            case ElementKind.Unsigned:
                ulong u = layout.Size switch
                {
                    1 => e[0],
                    2 => little ? BinaryPrimitives.ReadUInt16LittleEndian(e) : BinaryPrimitives.ReadUInt16BigEndian(e),
                    4 => little ? BinaryPrimitives.ReadUInt32LittleEndian(e) : BinaryPrimitives.ReadUInt32BigEndian(e),
                    _ => little ? BinaryPrimitives.ReadUInt64LittleEndian(e) : BinaryPrimitives.ReadUInt64BigEndian(e),
                };
                writer.WriteNumberValue(u);
                break;
            case ElementKind.Signed:
                long s = layout.Size switch
                {
                    1 => (sbyte)e[0],
                    2 => little ? BinaryPrimitives.ReadInt16LittleEndian(e) : BinaryPrimitives.ReadInt16BigEndian(e),
                    4 => little ? BinaryPrimitives.ReadInt32LittleEndian(e) : BinaryPrimitives.ReadInt32BigEndian(e),
                    _ => little ? BinaryPrimitives.ReadInt64LittleEndian(e) : BinaryPrimitives.ReadInt64BigEndian(e),
                };
                writer.WriteNumberValue(s);
                break;
            default:
                if (layout.Size == 2)
                {
                    WriteFloat(writer, HalfToSingle(little ? BinaryPrimitives.ReadUInt16LittleEndian(e) : BinaryPrimitives.ReadUInt16BigEndian(e)));
                }
                else if (layout.Size == 4)
                {
                    int bits = little ? BinaryPrimitives.ReadInt32LittleEndian(e) : BinaryPrimitives.ReadInt32BigEndian(e);
                    WriteFloat(writer, BitConverter.Int32BitsToSingle(bits));
                }
                else
                {
                    long bits = little ? BinaryPrimitives.ReadInt64LittleEndian(e) : BinaryPrimitives.ReadInt64BigEndian(e);
                    WriteFloat(writer, BitConverter.Int64BitsToDouble(bits));
                }

                break;
        }
    }

    // IEEE 754 binary16 to binary32; netstandard2.1 has no System.Half.
    private static float HalfToSingle(ushort half)
    {
        int sign = (half >> 15) & 1;
        int exponent = (half >> 10) & 0x1F;
        int fraction = half & 0x3FF;
        float magnitude = exponent switch
        {
            0 => fraction * (1f / (1 << 24)),
            31 => fraction == 0 ? float.PositiveInfinity : float.NaN,
            _ => (1f + (fraction / 1024f)) * (float)Math.Pow(2, exponent - 15),
        };
        return sign == 1 ? -magnitude : magnitude;
    }

    private enum ElementKind
    {
        Unsigned,
        Signed,
        Float,
    }

    // RFC 8746 §2: tag 64 + f·16 + s·8 + l·4 + ll, with f float, s signed, l little-endian, ll the size.
    private readonly struct TypedArray
    {
        private TypedArray(ElementKind kind, int size, bool littleEndian)
        {
            Kind = kind;
            Size = size;
            LittleEndian = littleEndian;
        }

        public ElementKind Kind { get; }

        public int Size { get; }

        public bool LittleEndian { get; }

        public static TypedArray Of(ulong tag)
        {
            int bits = (int)(tag - 64);
            bool isFloat = (bits & 0x10) != 0;
            bool signed = (bits & 0x08) != 0;
            bool little = (bits & 0x04) != 0;
            int ll = bits & 0x03;
            if (isFloat)
            {
                // Tags 80–87: ll alone gives the size (16, 32, 64, 128 bits); s is 0 below tag 88.
                int size = 2 << ll;
                if (size > 8)
                {
                    throw new FormatException($"CBOR typed array tag {tag} holds 128-bit floats, which no ROS type has.");
                }

                return new TypedArray(ElementKind.Float, size, little);
            }

            if (signed && ll == 0 && little)
            {
                throw new FormatException("CBOR tag 76 is reserved, not a typed array.");
            }

            return new TypedArray(signed ? ElementKind.Signed : ElementKind.Unsigned, 1 << ll, little);
        }
    }
}

namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System;
using System.Formats.Cbor;
using RosSharp.RosBridgeProtocol.Buffers;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// Scalar reads of one CBOR item (already checked well-formed), answering as the JSON that
/// <see cref="CborToJson"/> makes of it would; the <c>Try</c> forms say <c>false</c> where only
/// that JSON can tell.
/// </summary>
internal static class CborValue
{
    /// <summary>The JSON kind the item has after conversion.</summary>
    public static FieldKind KindOf(ReadOnlyMemory<byte> item)
    {
        CborReader reader = Open(item);
        switch (reader.PeekState())
        {
            case CborReaderState.StartMap:
                return FieldKind.Object;
            case CborReaderState.StartArray:
                return FieldKind.Array;
            case CborReaderState.Tag:
                // Only typed arrays are left: uint8 ones are base64 text, the others lists.
                return TypedArray.IsByteTag((ulong)reader.PeekTag()) ? FieldKind.String : FieldKind.Array;
            case CborReaderState.TextString or CborReaderState.StartIndefiniteLengthTextString:
            case CborReaderState.ByteString or CborReaderState.StartIndefiniteLengthByteString:
                return FieldKind.String;
            case CborReaderState.UnsignedInteger or CborReaderState.NegativeInteger:
                return FieldKind.Number;
            case CborReaderState.HalfPrecisionFloat or CborReaderState.SinglePrecisionFloat:
                float f = reader.ReadSingle();
                return float.IsNaN(f) || float.IsInfinity(f) ? FieldKind.Null : FieldKind.Number;
            case CborReaderState.DoublePrecisionFloat:
                double d = reader.ReadDouble();
                return double.IsNaN(d) || double.IsInfinity(d) ? FieldKind.Null : FieldKind.Number;
            case CborReaderState.Boolean:
                return FieldKind.Boolean;
            default:
                return FieldKind.Null;
        }
    }

    /// <summary>The text of a definite text string.</summary>
    public static bool TryGetText(ReadOnlyMemory<byte> item, out string? text)
    {
        CborReader reader = Open(item);
        if (reader.PeekState() != CborReaderState.TextString)
        {
            text = null;
            return false;
        }

        text = Utf8Text.Decode(reader.ReadDefiniteLengthTextStringBytes().Span);
        return true;
    }

    /// <summary>The item if it is a boolean, else <c>null</c>.</summary>
    public static bool? GetBoolean(ReadOnlyMemory<byte> item)
    {
        CborReader reader = Open(item);
        return reader.PeekState() == CborReaderState.Boolean ? reader.ReadBoolean() : null;
    }

    /// <summary>A CBOR integer that fits <see cref="long"/>.</summary>
    public static bool TryGetInteger(ReadOnlyMemory<byte> item, out long number)
    {
        CborReader reader = Open(item);
        CborReaderState state = reader.PeekState();
        if (state is CborReaderState.UnsignedInteger or CborReaderState.NegativeInteger)
        {
            try
            {
                number = reader.ReadInt64();
                return true;
            }
            catch (OverflowException)
            {
            }
        }

        number = 0;
        return false;
    }

    /// <summary>A CBOR integer up to 2^53 or a finite double, which read the same through JSON text.</summary>
    public static bool TryGetDouble(ReadOnlyMemory<byte> item, out double number)
    {
        CborReader reader = Open(item);
        switch (reader.PeekState())
        {
            case CborReaderState.UnsignedInteger or CborReaderState.NegativeInteger when TryGetInteger(item, out long integer) && Math.Abs(integer) <= 1L << 53:
                number = integer;
                return true;
            case CborReaderState.DoublePrecisionFloat:
                number = reader.ReadDouble();
                return !double.IsNaN(number) && !double.IsInfinity(number);
            default:
                number = 0;
                return false;
        }
    }

    // Annotation tags say nothing JSON keeps; the conversion writes the value they annotate.
    private static CborReader Open(ReadOnlyMemory<byte> item)
    {
        var reader = new CborReader(item, CborConformanceMode.Lax);
        while (reader.PeekState() == CborReaderState.Tag && !TypedArray.IsTypedArrayTag((ulong)reader.PeekTag()))
        {
            reader.ReadTag();
        }

        return reader;
    }
}

namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System.Formats.Cbor;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// A number member, from a CBOR integer or float, and the elements of an RFC 8746 typed array
/// read into an array of it.
/// </summary>
internal abstract class NumberDecoder<T> : CborDecoder<T>
{
    // Integers up to 2^53 convert to float and double exactly as their decimal text parses, in
    // both serializers; beyond that, Newtonsoft's double-then-float may round differently.
    protected const ulong ExactInDouble = 1UL << 53;

    public override T Read(CborReader reader, bool ignoreCase, int depth)
    {
        SkipAnnotations(reader);
        switch (reader.PeekState())
        {
            case CborReaderState.UnsignedInteger:
                return FromUnsigned(reader.ReadUInt64());
            case CborReaderState.NegativeInteger:
                ulong encoded = reader.ReadCborNegativeIntegerRepresentation();
                return encoded > long.MaxValue ? throw Mismatch() : FromSigned(-1L - (long)encoded);
            case CborReaderState.DoublePrecisionFloat:
                return FromDouble(reader.ReadDouble());
            case CborReaderState.SinglePrecisionFloat or CborReaderState.HalfPrecisionFloat:
                // Encoders that shrink floats do it only where no precision is lost; the value is exact.
                return FromSingle(reader.ReadSingle());
            default:
                return IsNull(reader) ? FromNull() : throw Mismatch();
        }
    }

    /// <summary>One element of a typed array.</summary>
    public T FromElement(in TypedArray layout, System.ReadOnlySpan<byte> element) => layout.Kind switch
    {
        TypedArrayKind.Unsigned => FromUnsigned(layout.ReadUnsigned(element)),
        TypedArrayKind.Signed => FromSigned(layout.ReadSigned(element)),
        _ when layout.Size == 8 => FromDouble(layout.ReadDouble(element)),
        _ => FromSingle(layout.ReadSingle(element)),
    };

    protected abstract T FromUnsigned(ulong value);

    protected abstract T FromSigned(long value);

    protected abstract T FromDouble(double value);

    protected abstract T FromSingle(float value);

    protected abstract T FromNull();

    protected static CborMismatchException Mismatch() => new($"The CBOR value does not fit {typeof(T).Name} directly.");
}

namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System;

/// <summary>
/// An integer member of any width, from a CBOR integer in its range only: a float or a null,
/// which the serializers take or refuse by rules of their own, goes the JSON route.
/// </summary>
internal sealed class IntegerDecoder<T> : NumberDecoder<T>
{
    private readonly long min;
    private readonly ulong max;
    private readonly Func<long, T> fromSigned;
    private readonly Func<ulong, T> fromUnsigned;

    public IntegerDecoder(long min, ulong max, Func<long, T> fromSigned, Func<ulong, T> fromUnsigned)
    {
        this.min = min;
        this.max = max;
        this.fromSigned = fromSigned;
        this.fromUnsigned = fromUnsigned;
    }

    protected override T FromUnsigned(ulong value) => value <= max ? fromUnsigned(value) : throw Mismatch();

    protected override T FromSigned(long value) =>
        value >= min && (value < 0 || (ulong)value <= max) ? fromSigned(value) : throw Mismatch();

    protected override T FromDouble(double value) => throw Mismatch();

    protected override T FromSingle(float value) => throw Mismatch();

    protected override T FromNull() => throw Mismatch();
}

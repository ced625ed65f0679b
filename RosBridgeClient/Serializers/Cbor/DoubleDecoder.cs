namespace RosSharp.RosBridgeClient.Serializers.Cbor;

/// <summary>
/// A <c>float64</c> member, from a CBOR double exactly (NaN and ±Infinity kept, see
/// <see cref="FloatDecoder"/>), or an integer. A CBOR single goes the JSON route, which reads it
/// through its shortest decimal text.
/// </summary>
internal sealed class DoubleDecoder : NumberDecoder<double>
{
    protected override double FromUnsigned(ulong value) => value <= ExactInDouble ? value : throw Mismatch();

    protected override double FromSigned(long value) => value >= -(long)ExactInDouble && value <= (long)ExactInDouble ? value : throw Mismatch();

    protected override double FromDouble(double value) => value;

    protected override double FromSingle(float value) => throw Mismatch();

    protected override double FromNull() => double.NaN;
}

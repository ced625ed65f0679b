namespace RosSharp.RosBridgeClient.Serializers.Cbor;

/// <summary>
/// A <c>float64</c> member, from a CBOR float (NaN and ±Infinity kept, see <see cref="FloatDecoder"/>)
/// or an integer. A half or single — what encoders that shrink floats write where that loses
/// nothing; rosbridge always writes doubles — is taken at its exact value, where the JSON route
/// read it through its shortest decimal text (0.1f as 0.1, not 0.10000000149011612).
/// </summary>
internal sealed class DoubleDecoder : NumberDecoder<double>
{
    protected override double FromUnsigned(ulong value) => value <= ExactInDouble ? value : throw Mismatch();

    protected override double FromSigned(long value) => value >= -(long)ExactInDouble && value <= (long)ExactInDouble ? value : throw Mismatch();

    protected override double FromDouble(double value) => value;

    protected override double FromSingle(float value) => value;

    protected override double FromNull() => double.NaN;
}

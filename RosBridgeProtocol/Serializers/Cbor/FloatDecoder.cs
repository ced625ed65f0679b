namespace RosSharp.RosBridgeClient.Serializers.Cbor;

/// <summary>
/// A <c>float32</c> member. A CBOR single (a typed array's element) is taken exactly; a CBOR
/// double, as rosbridge writes every Python float, is rounded to the nearest float. NaN and
/// ±Infinity are kept as they came: the JSON route turned them into <c>null</c>, read back as
/// NaN, only because JSON has no other form for them. <c>null</c> is NaN, as in JSON.
/// </summary>
internal sealed class FloatDecoder : NumberDecoder<float>
{
    protected override float FromUnsigned(ulong value) => value <= ExactInDouble ? value : throw Mismatch();

    protected override float FromSigned(long value) => value >= -(long)ExactInDouble && value <= (long)ExactInDouble ? value : throw Mismatch();

    protected override float FromDouble(double value) => (float)value;

    protected override float FromSingle(float value) => value;

    protected override float FromNull() => float.NaN;
}

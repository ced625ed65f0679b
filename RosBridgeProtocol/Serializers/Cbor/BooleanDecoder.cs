namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System.Formats.Cbor;

/// <summary>A <c>bool</c> member, from CBOR true or false only, as both serializers read JSON.</summary>
internal sealed class BooleanDecoder : CborDecoder<bool>
{
    public override bool Read(CborReader reader, bool ignoreCase, int depth)
    {
        SkipAnnotations(reader);
        return reader.PeekState() == CborReaderState.Boolean
            ? reader.ReadBoolean()
            : throw new CborMismatchException("The CBOR value is not a boolean.");
    }
}

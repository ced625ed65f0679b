namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System.Formats.Cbor;
using RosSharp.RosBridgeProtocol.Buffers;

/// <summary>A <c>string</c> member: decoded once, from the frame's UTF-8 to the string the member holds.</summary>
internal sealed class TextDecoder : CborDecoder<string?>
{
    public override string? Read(CborReader reader, bool ignoreCase, int depth)
    {
        SkipAnnotations(reader);
        switch (reader.PeekState())
        {
            case CborReaderState.TextString:
                return Utf8Text.Decode(reader.ReadDefiniteLengthTextStringBytes().Span);
            case CborReaderState.StartIndefiniteLengthTextString:
                return reader.ReadTextString();
            default:
                // A byte string would be base64 text on the JSON route; a number is refused there.
                return IsNull(reader) ? null : throw new CborMismatchException("The CBOR value is not a text string.");
        }
    }
}

namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System.Collections.Generic;
using System.Formats.Cbor;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// A <c>uint8[]</c> (or <c>char[]</c>) member, from a CBOR byte string as rosbridge sends it,
/// with one copy out of the frame; also from the <c>uint8</c> typed arrays (tags 64, 68) and from
/// a list of integers 0–255, which the serializers read from JSON too.
/// </summary>
internal sealed class ByteArrayDecoder : CborDecoder<byte[]?>
{
    private static readonly IntegerDecoder<byte> Element = new(byte.MinValue, byte.MaxValue, v => (byte)v, v => (byte)v);

    public override byte[]? Read(CborReader reader, bool ignoreCase, int depth)
    {
        SkipAnnotations(reader);
        switch (reader.PeekState())
        {
            case CborReaderState.ByteString:
                return reader.ReadDefiniteLengthByteString().ToArray();
            case CborReaderState.StartIndefiniteLengthByteString:
                return reader.ReadByteString();
            case CborReaderState.Tag when TypedArray.IsByteTag((ulong)reader.PeekTag()):
                reader.ReadTag();
                return reader.PeekState() == CborReaderState.ByteString ? reader.ReadDefiniteLengthByteString().ToArray() : reader.ReadByteString();
            case CborReaderState.StartArray:
                int? length = reader.ReadStartArray();
                var bytes = length is { } n ? new List<byte>(n) : new List<byte>();
                while (reader.PeekState() != CborReaderState.EndArray)
                {
                    bytes.Add(Element.Read(reader, ignoreCase, depth + 1));
                }

                reader.ReadEndArray();
                return bytes.ToArray();
            default:
                return IsNull(reader) ? null : throw new CborMismatchException("The CBOR value is not a byte string.");
        }
    }
}

namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System.Formats.Cbor;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// Reads one CBOR item straight into a <typeparamref name="T"/>, as the serializers would read the
/// JSON that <see cref="CborToJson"/> makes of it. It only reads what it is sure of: anything
/// else (a value of another kind than the member's, a number out of range) throws
/// <see cref="CborMismatchException"/>, and the caller takes the JSON route instead, which then
/// succeeds or fails exactly as it always has.
/// </summary>
internal abstract class CborDecoder<T> : CborDecoder
{
    /// <param name="reader">Positioned at the item; left after it.</param>
    /// <param name="ignoreCase">Whether member names match case-insensitively when no name matches exactly (Newtonsoft's rule).</param>
    /// <param name="depth">How deep in the payload the item is.</param>
    public abstract T Read(CborReader reader, bool ignoreCase, int depth);

    /// <summary>Skips tags that only annotate a value (dates, bignums), as the JSON conversion does.</summary>
    protected static void SkipAnnotations(CborReader reader)
    {
        while (reader.PeekState() == CborReaderState.Tag && !TypedArray.IsTypedArrayTag((ulong)reader.PeekTag()))
        {
            reader.ReadTag();
        }
    }

    /// <summary>Whether the next item is one the JSON conversion writes as <c>null</c>: null, undefined, a simple value.</summary>
    protected static bool IsNull(CborReader reader)
    {
        CborReaderState state = reader.PeekState();
        if (state == CborReaderState.Null)
        {
            reader.ReadNull();
            return true;
        }

        if (state == CborReaderState.SimpleValue)
        {
            reader.ReadSimpleValue();
            return true;
        }

        return false;
    }
}

/// <summary>The untyped face of <see cref="CborDecoder{T}"/>, for the cache.</summary>
internal abstract class CborDecoder
{
}

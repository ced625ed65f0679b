namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System;
using System.Collections.Generic;
using System.Formats.Cbor;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// An array member (<c>T[]</c>), from a CBOR array, or for numbers from an RFC 8746 typed array
/// (rosbridge's form of numeric arrays), read element by element out of the frame's bytes.
/// </summary>
internal sealed class ArrayDecoder<T> : CborDecoder<T[]?>
{
    private readonly CborDecoder<T> element;

    public ArrayDecoder(CborDecoder<T> element)
    {
        this.element = element;
    }

    public override T[]? Read(CborReader reader, bool ignoreCase, int depth)
    {
        SkipAnnotations(reader);
        switch (reader.PeekState())
        {
            case CborReaderState.StartArray:
                return ReadList(reader, ignoreCase, depth);
            case CborReaderState.Tag when element is NumberDecoder<T> number && !TypedArray.IsByteTag((ulong)reader.PeekTag()):
                return ReadTyped(reader, number);
            default:
                return IsNull(reader) ? null : throw new CborMismatchException("The CBOR value is not an array.");
        }
    }

    private static T[] ReadTyped(CborReader reader, NumberDecoder<T> number)
    {
        ulong tag = (ulong)reader.ReadTag();
        if (reader.PeekState() != CborReaderState.ByteString)
        {
            throw new CborMismatchException("The typed array is not one definite byte string.");
        }

        ReadOnlySpan<byte> bytes = reader.ReadDefiniteLengthByteString().Span;
        TypedArray layout = TypedArray.Of(tag);
        var values = new T[layout.CountOf(bytes.Length, tag)];
        for (int i = 0; i < values.Length; i++)
        {
            values[i] = number.FromElement(layout, bytes.Slice(i * layout.Size, layout.Size));
        }

        return values;
    }

    private T[] ReadList(CborReader reader, bool ignoreCase, int depth)
    {
        if (depth >= CborDecoders.MaxDepth)
        {
            throw new CborMismatchException("The CBOR array is nested too deep to read directly.");
        }

        int? length = reader.ReadStartArray();
        T[] values;
        if (length is { } n)
        {
            values = new T[n];
            for (int i = 0; i < n; i++)
            {
                values[i] = element.Read(reader, ignoreCase, depth + 1);
            }
        }
        else
        {
            var list = new List<T>();
            while (reader.PeekState() != CborReaderState.EndArray)
            {
                list.Add(element.Read(reader, ignoreCase, depth + 1));
            }

            values = list.ToArray();
        }

        reader.ReadEndArray();
        return values;
    }
}

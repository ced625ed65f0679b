namespace RosSharp.RosBridgeProtocol.Compression;

using System;
using System.Buffers.Binary;
using System.Text;
using RosSharp.RosBridgeProtocol.Buffers;

/// <summary>
/// A CBOR encoder for outgoing frames (the bridge's <c>compression: "cbor"</c> publishes), written as rosbridge's Python encoder writes
/// (definite lengths, the shortest argument form, floats as 64-bit), into a pooled buffer. Unlike
/// <see cref="System.Formats.Cbor.CborWriter"/> it takes text as UTF-8, so strings go from the
/// JSON's bytes to the frame's without UTF-16 in between, and it hands out the span of a byte
/// string to fill, so base64 is decoded once, straight into the frame.
/// </summary>
public sealed class CborOutput : IDisposable
{
    private readonly PooledBufferWriter buffer;

    /// <summary>An encoder whose pooled buffer starts with room for <paramref name="initialCapacity"/> bytes (at least 256).</summary>
    /// <param name="initialCapacity">About how long the frame will be.</param>
    public CborOutput(int initialCapacity)
    {
        buffer = new PooledBufferWriter(Math.Max(initialCapacity, 256));
    }

    /// <summary>The header of a map of <paramref name="count"/> pairs; the keys and values follow, alternating.</summary>
    /// <param name="count">How many key-value pairs follow.</param>
    public void WriteMapHeader(int count) => WriteHeader(5, (ulong)count);

    /// <summary>The header of an array of <paramref name="count"/> items, which follow.</summary>
    /// <param name="count">How many items follow.</param>
    public void WriteArrayHeader(int count) => WriteHeader(4, (ulong)count);

    /// <summary>A tag (major type 6) on the item that follows, for example an RFC 8746 typed array.</summary>
    /// <param name="tag">The tag number.</param>
    public void WriteTag(ulong tag) => WriteHeader(6, tag);

    /// <summary>An integer, as an unsigned or a negative integer in its shortest form.</summary>
    /// <param name="value">The integer.</param>
    public void WriteInt64(long value)
    {
        if (value < 0)
        {
            WriteHeader(1, (ulong)(-1 - value));
        }
        else
        {
            WriteHeader(0, (ulong)value);
        }
    }

    /// <summary>An unsigned integer in its shortest form.</summary>
    /// <param name="value">The integer.</param>
    public void WriteUInt64(ulong value) => WriteHeader(0, value);

    /// <summary>A 64-bit float, as rosbridge writes every float.</summary>
    /// <param name="value">The number.</param>
    public void WriteDouble(double value)
    {
        Span<byte> span = buffer.GetSpan(9);
        span[0] = 0xFB;
        BinaryPrimitives.WriteInt64BigEndian(span.Slice(1), BitConverter.DoubleToInt64Bits(value));
        buffer.Advance(9);
    }

    /// <summary><c>true</c> or <c>false</c>.</summary>
    /// <param name="value">The value.</param>
    public void WriteBoolean(bool value) => WriteByte(value ? (byte)0xF5 : (byte)0xF4);

    /// <summary><c>null</c>.</summary>
    public void WriteNull() => WriteByte(0xF6);

    /// <summary>A text string from its UTF-8 bytes.</summary>
    /// <param name="utf8">The text, UTF-8 encoded.</param>
    public void WriteText(ReadOnlySpan<byte> utf8)
    {
        WriteHeader(3, (ulong)utf8.Length);
        utf8.CopyTo(buffer.GetSpan(utf8.Length));
        buffer.Advance(utf8.Length);
    }

    /// <summary>A text string.</summary>
    /// <param name="text">The text, written as UTF-8.</param>
    public void WriteText(string text)
    {
        int length = Encoding.UTF8.GetByteCount(text);
        WriteHeader(3, (ulong)length);
        Encoding.UTF8.GetBytes(text, buffer.GetSpan(length));
        buffer.Advance(length);
    }

    /// <summary>The header of a byte string of <paramref name="length"/> bytes and the span to fill with them; <see cref="Advance"/> once filled.</summary>
    /// <param name="length">How many bytes the string holds.</param>
    public Span<byte> StartByteString(int length)
    {
        WriteHeader(2, (ulong)length);
        return buffer.GetSpan(length).Slice(0, length);
    }

    /// <summary>Moves past <paramref name="count"/> bytes filled in the span <see cref="StartByteString"/> gave.</summary>
    /// <param name="count">How many bytes were filled.</param>
    public void Advance(int count) => buffer.Advance(count);

    /// <summary>The frame written, in an array of its own length.</summary>
    public byte[] ToArray()
    {
        (byte[] rented, int length) = buffer.Detach();
        try
        {
            return rented.AsSpan(0, length).ToArray();
        }
        finally
        {
            System.Buffers.ArrayPool<byte>.Shared.Return(rented);
        }
    }

    /// <summary>Returns the pooled buffer; call it after <see cref="ToArray"/>, or instead of it.</summary>
    public void Dispose() => buffer.Release();

    private void WriteByte(byte value)
    {
        buffer.GetSpan(1)[0] = value;
        buffer.Advance(1);
    }

    private void WriteHeader(int major, ulong argument)
    {
        Span<byte> span = buffer.GetSpan(9);
        byte initial = (byte)(major << 5);
        if (argument < 24)
        {
            span[0] = (byte)(initial | (byte)argument);
            buffer.Advance(1);
        }
        else if (argument <= byte.MaxValue)
        {
            span[0] = (byte)(initial | 24);
            span[1] = (byte)argument;
            buffer.Advance(2);
        }
        else if (argument <= ushort.MaxValue)
        {
            span[0] = (byte)(initial | 25);
            BinaryPrimitives.WriteUInt16BigEndian(span.Slice(1), (ushort)argument);
            buffer.Advance(3);
        }
        else if (argument <= uint.MaxValue)
        {
            span[0] = (byte)(initial | 26);
            BinaryPrimitives.WriteUInt32BigEndian(span.Slice(1), (uint)argument);
            buffer.Advance(5);
        }
        else
        {
            span[0] = (byte)(initial | 27);
            BinaryPrimitives.WriteUInt64BigEndian(span.Slice(1), argument);
            buffer.Advance(9);
        }
    }
}

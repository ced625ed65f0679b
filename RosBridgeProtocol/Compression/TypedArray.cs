namespace RosSharp.RosBridgeProtocol.Compression;

using System;
using System.Buffers.Binary;

/// <summary>
/// The element layout of an RFC 8746 typed array (CBOR tags 64–87), which rosbridge's
/// <c>cbor_conversion.py</c> writes for numeric arrays: tag 64 + f·16 + s·8 + l·4 + ll, with f
/// float, s signed, l little-endian, ll the size. Read by both the JSON conversion and the direct
/// decoder, so both take the same tags and refuse the same ones.
/// </summary>
internal readonly struct TypedArray
{
    private TypedArray(TypedArrayKind kind, int size, bool littleEndian)
    {
        Kind = kind;
        Size = size;
        LittleEndian = littleEndian;
    }

    public TypedArrayKind Kind { get; }

    /// <summary>The bytes of one element.</summary>
    public int Size { get; }

    public bool LittleEndian { get; }

    /// <summary>Whether <paramref name="tag"/> is a typed array's (64–87).</summary>
    public static bool IsTypedArrayTag(ulong tag) => tag >= 64 && tag <= 87;

    /// <summary>Tags 64 and 68: <c>uint8</c> arrays, which rosbridge's JSON carries as base64 like a byte string.</summary>
    public static bool IsByteTag(ulong tag) => tag is 64 or 68;

    /// <exception cref="FormatException">The tag is reserved or holds 128-bit floats.</exception>
    public static TypedArray Of(ulong tag)
    {
        int bits = (int)(tag - 64);
        bool isFloat = (bits & 0x10) != 0;
        bool signed = (bits & 0x08) != 0;
        bool little = (bits & 0x04) != 0;
        int ll = bits & 0x03;
        if (isFloat)
        {
            // Tags 80–87: ll alone gives the size (16, 32, 64, 128 bits); s is 0 below tag 88.
            int size = 2 << ll;
            if (size > 8)
            {
                throw new FormatException($"CBOR typed array tag {tag} holds 128-bit floats, which no ROS type has.");
            }

            return new TypedArray(TypedArrayKind.Float, size, little);
        }

        if (signed && ll == 0 && little)
        {
            throw new FormatException("CBOR tag 76 is reserved, not a typed array.");
        }

        return new TypedArray(signed ? TypedArrayKind.Signed : TypedArrayKind.Unsigned, 1 << ll, little);
    }

    /// <summary>The number of elements in <paramref name="byteCount"/> bytes.</summary>
    /// <exception cref="FormatException">The bytes are not a whole number of elements.</exception>
    public int CountOf(int byteCount, ulong tag)
    {
        if (byteCount % Size != 0)
        {
            throw new FormatException($"CBOR typed array tag {tag} holds {byteCount} bytes, not a whole number of {Size}-byte elements.");
        }

        return byteCount / Size;
    }

    /// <summary>An unsigned element (<see cref="TypedArrayKind.Unsigned"/>).</summary>
    public ulong ReadUnsigned(ReadOnlySpan<byte> e) => Size switch
    {
        1 => e[0],
        2 => LittleEndian ? BinaryPrimitives.ReadUInt16LittleEndian(e) : BinaryPrimitives.ReadUInt16BigEndian(e),
        4 => LittleEndian ? BinaryPrimitives.ReadUInt32LittleEndian(e) : BinaryPrimitives.ReadUInt32BigEndian(e),
        _ => LittleEndian ? BinaryPrimitives.ReadUInt64LittleEndian(e) : BinaryPrimitives.ReadUInt64BigEndian(e),
    };

    /// <summary>A signed element (<see cref="TypedArrayKind.Signed"/>).</summary>
    public long ReadSigned(ReadOnlySpan<byte> e) => Size switch
    {
        1 => (sbyte)e[0],
        2 => LittleEndian ? BinaryPrimitives.ReadInt16LittleEndian(e) : BinaryPrimitives.ReadInt16BigEndian(e),
        4 => LittleEndian ? BinaryPrimitives.ReadInt32LittleEndian(e) : BinaryPrimitives.ReadInt32BigEndian(e),
        _ => LittleEndian ? BinaryPrimitives.ReadInt64LittleEndian(e) : BinaryPrimitives.ReadInt64BigEndian(e),
    };

    /// <summary>A 16- or 32-bit float element, exactly.</summary>
    public float ReadSingle(ReadOnlySpan<byte> e)
    {
        if (Size == 2)
        {
            return HalfToSingle(LittleEndian ? BinaryPrimitives.ReadUInt16LittleEndian(e) : BinaryPrimitives.ReadUInt16BigEndian(e));
        }

        int bits = LittleEndian ? BinaryPrimitives.ReadInt32LittleEndian(e) : BinaryPrimitives.ReadInt32BigEndian(e);
        return BitConverter.Int32BitsToSingle(bits);
    }

    /// <summary>A 64-bit float element.</summary>
    public double ReadDouble(ReadOnlySpan<byte> e)
    {
        long bits = LittleEndian ? BinaryPrimitives.ReadInt64LittleEndian(e) : BinaryPrimitives.ReadInt64BigEndian(e);
        return BitConverter.Int64BitsToDouble(bits);
    }

    // IEEE 754 binary16 to binary32; netstandard2.1 has no System.Half.
    private static float HalfToSingle(ushort half)
    {
        int sign = (half >> 15) & 1;
        int exponent = (half >> 10) & 0x1F;
        int fraction = half & 0x3FF;
        float magnitude = exponent switch
        {
            0 => fraction * (1f / (1 << 24)),
            31 => fraction == 0 ? float.PositiveInfinity : float.NaN,
            _ => (1f + (fraction / 1024f)) * (float)Math.Pow(2, exponent - 15),
        };
        return sign == 1 ? -magnitude : magnitude;
    }
}

namespace RosSharp.RosBridgeProtocol.Compression;

using System;
using System.Buffers.Binary;
using System.IO;
using System.IO.Compression;

/// <summary>
/// Packs JSON text into a PNG as rosbridge's <c>internal/pngcompression.py</c> does: the UTF-8
/// bytes are the pixels of an 8-bit RGB image <c>floor(sqrt(n/3))</c> pixels wide and
/// <c>ceil(n/3/width)</c> high, the last row padded with <c>\n</c>, and the file is sent base64.
/// </summary>
public static class PngWriter
{
    /// <summary>The <c>{"op":"png","data":…}</c> message for the JSON text <paramref name="utf8Json"/>.</summary>
    public static byte[] Message(byte[] utf8Json)
    {
        // Base64 needs no JSON escaping, so the envelope is written directly.
        string text = "{\"op\":\"png\",\"data\":\"" + Convert.ToBase64String(Encode(utf8Json)) + "\"}";
        return System.Text.Encoding.UTF8.GetBytes(text);
    }

    /// <summary>The PNG file holding <paramref name="text"/>.</summary>
    internal static byte[] Encode(byte[] text)
    {
        // rosbridge divides by the width; any publish is far longer than the 3 bytes it takes to be 1.
        int width = Math.Max(1, (int)Math.Floor(Math.Sqrt(text.Length / 3.0)));
        int height = (int)Math.Ceiling(text.Length / 3.0 / width);
        int stride = width * 3;

        using var file = new MemoryStream();
        file.Write(PngText.Signature);
        Span<byte> header = stackalloc byte[13];
        BinaryPrimitives.WriteUInt32BigEndian(header, (uint)width);
        BinaryPrimitives.WriteUInt32BigEndian(header.Slice(4), (uint)height);
        header[8] = 8; // bits per sample
        header[9] = 2; // RGB
        WriteChunk(file, "IHDR", header);

        using var pixels = new MemoryStream();
#if NET6_0_OR_GREATER
        using (var zlib = new ZLibStream(pixels, CompressionLevel.Optimal, leaveOpen: true))
        {
            WriteRows(zlib, text, height, stride);
        }
#else
        // No ZLibStream before .NET 6: the zlib wrapping (RFC 1950) around raw deflate by hand, a
        // 2-byte header (deflate, 32 KiB window, best compression) and the Adler-32 of the rows.
        pixels.WriteByte(0x78);
        pixels.WriteByte(0xDA);
        using (var deflate = new DeflateStream(pixels, CompressionLevel.Optimal, leaveOpen: true))
        {
            WriteRows(deflate, text, height, stride);
        }

        Span<byte> adler = stackalloc byte[4];
        BinaryPrimitives.WriteUInt32BigEndian(adler, Adler32(text, height, stride));
        pixels.Write(adler);
#endif

        WriteChunk(file, "IDAT", pixels.GetBuffer().AsSpan(0, (int)pixels.Length));
        WriteChunk(file, "IEND", ReadOnlySpan<byte>.Empty);
        return file.ToArray();
    }

    /// <summary>The image's rows, each behind its filter byte (None: the text's bytes as they are), the last padded with <c>\n</c>.</summary>
    private static void WriteRows(Stream output, byte[] text, int height, int stride)
    {
        for (int row = 0; row < height; row++)
        {
            output.WriteByte(0);
            int start = row * stride;
            int present = Math.Max(0, Math.Min(stride, text.Length - start));
            output.Write(text, start, present);
            for (int pad = present; pad < stride; pad++)
            {
                output.WriteByte((byte)'\n');
            }
        }
    }

#if !NET6_0_OR_GREATER
    /// <summary>The Adler-32 of the bytes <see cref="WriteRows"/> writes, without writing them.</summary>
    private static uint Adler32(byte[] text, int height, int stride)
    {
        const uint Modulus = 65521;
        uint a = 1;
        uint b = 0;
        for (int row = 0; row < height; row++)
        {
            int start = row * stride;
            for (int column = -1; column < stride; column++)
            {
                int index = start + column;
                uint value = column < 0 ? 0u : index < text.Length ? text[index] : (uint)'\n';
                a = (a + value) % Modulus;
                b = (b + a) % Modulus;
            }
        }

        return (b << 16) | a;
    }
#endif

    private static void WriteChunk(Stream file, string type, ReadOnlySpan<byte> data)
    {
        Span<byte> length = stackalloc byte[4];
        BinaryPrimitives.WriteUInt32BigEndian(length, (uint)data.Length);
        file.Write(length);
        byte[] typeAndData = new byte[4 + data.Length];
        System.Text.Encoding.ASCII.GetBytes(type, typeAndData);
        data.CopyTo(typeAndData.AsSpan(4));
        file.Write(typeAndData);
        BinaryPrimitives.WriteUInt32BigEndian(length, Crc32.Append(0, typeAndData));
        file.Write(length);
    }
}

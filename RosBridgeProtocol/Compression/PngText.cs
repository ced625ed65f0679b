namespace RosSharp.RosBridgeProtocol.Compression;

using System;
using System.Buffers.Binary;
using System.IO;
using System.IO.Compression;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// Unpacks the <c>data</c> of a rosbridge <c>png</c> message: base64 of a PNG whose pixels are the
/// UTF-8 JSON text of the message, three bytes per RGB pixel, row after row, padded with <c>\n</c>
/// to fill the last row (rosbridge's <c>internal/pngcompression.py</c>, which writes it with PIL).
/// Only what that produces is read: 8-bit RGB, not interlaced, any of the five row filters.
/// </summary>
internal static class PngText
{
    private const int BytesPerPixel = 3;

    /// <summary>The PNG file signature.</summary>
    public static ReadOnlySpan<byte> Signature => new byte[] { 0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A };

    /// <summary>The packed text, its <c>\n</c> padding removed.</summary>
    /// <param name="base64">The <c>data</c> field.</param>
    /// <param name="maxBytes">The most text to unpack; a PNG declaring more is refused before anything is inflated.</param>
    /// <exception cref="FormatException">The data is not such a PNG, or is larger than <paramref name="maxBytes"/>.</exception>
    public static byte[] Decode(string base64, long maxBytes)
    {
        byte[] png = System.Convert.FromBase64String(base64);
        ReadOnlySpan<byte> rest = png;
        if (!rest.StartsWith(Signature))
        {
            throw new FormatException("The png data is not a PNG file.");
        }

        rest = rest.Slice(Signature.Length);
        int width = 0;
        int height = 0;
        using var compressed = new MemoryStream();
        bool ended = false;
        while (!ended)
        {
            if (rest.Length < 12)
            {
                throw new FormatException("The PNG ends inside a chunk.");
            }

            uint length = BinaryPrimitives.ReadUInt32BigEndian(rest);
            if (length > rest.Length - 12)
            {
                throw new FormatException("A PNG chunk runs past the end of the file.");
            }

            ReadOnlySpan<byte> typeAndData = rest.Slice(4, 4 + (int)length);
            ReadOnlySpan<byte> data = typeAndData.Slice(4);
            if (Crc32.Append(0, typeAndData) != BinaryPrimitives.ReadUInt32BigEndian(rest.Slice(8 + (int)length)))
            {
                throw new FormatException("A PNG chunk's CRC does not match.");
            }

            string type = System.Text.Encoding.ASCII.GetString(typeAndData.Slice(0, 4).ToArray());
            switch (type)
            {
                case "IHDR":
                    if (data.Length != 13)
                    {
                        throw new FormatException("The PNG header is malformed.");
                    }

                    uint w = BinaryPrimitives.ReadUInt32BigEndian(data);
                    uint h = BinaryPrimitives.ReadUInt32BigEndian(data.Slice(4));
                    if (data[8] != 8 || data[9] != 2 || data[10] != 0 || data[11] != 0 || data[12] != 0)
                    {
                        throw new FormatException("The PNG is not 8-bit RGB without interlacing, as rosbridge writes it.");
                    }

                    // Checked before anything is inflated, so a small file cannot claim a huge text.
                    if (w == 0 || h == 0 || (ulong)w * h * BytesPerPixel > (ulong)Math.Min(maxBytes, int.MaxValue / 2))
                    {
                        throw new FormatException($"The PNG declares {w}×{h} pixels, more than the {maxBytes} bytes a message may have.");
                    }

                    width = (int)w;
                    height = (int)h;
                    break;
                case "IDAT":
                    if (width == 0)
                    {
                        throw new FormatException("The PNG has image data before its header.");
                    }

                    compressed.Write(data.ToArray(), 0, data.Length);
                    if (compressed.Length > maxBytes)
                    {
                        throw new FormatException($"The PNG's image data is larger than the {maxBytes} bytes a message may have.");
                    }

                    break;
                case "IEND":
                    ended = true;
                    break;
                default:
                    // Ancillary chunks (PIL writes none here, other encoders may) carry nothing of the text.
                    break;
            }

            rest = rest.Slice(12 + (int)length);
        }

        if (width == 0)
        {
            throw new FormatException("The PNG has no header.");
        }

        int stride = width * BytesPerPixel;
        byte[] filtered = Inflate(compressed, (long)(stride + 1) * height);
        byte[] text = Unfilter(filtered, stride, height);
        int end = text.Length;
        while (end > 0 && text[end - 1] == (byte)'\n')
        {
            end--;
        }

        if (end == text.Length)
        {
            return text;
        }

        var trimmed = new byte[end];
        Buffer.BlockCopy(text, 0, trimmed, 0, end);
        return trimmed;
    }

    private static byte[] Inflate(MemoryStream zlib, long expected)
    {
        // zlib (RFC 1950): a 2-byte header (deflate, no preset dictionary), deflate data, Adler-32.
        byte[] bytes = zlib.GetBuffer();
        if (zlib.Length < 6 || (bytes[0] & 0x0F) != 8 || (bytes[1] & 0x20) != 0 || ((bytes[0] << 8) | bytes[1]) % 31 != 0)
        {
            throw new FormatException("The PNG's image data is not a zlib stream.");
        }

        var output = new byte[expected];
        using var deflate = new DeflateStream(new MemoryStream(bytes, 2, (int)zlib.Length - 2), CompressionMode.Decompress);
        int read = 0;
        while (read < output.Length)
        {
            int n = deflate.Read(output, read, output.Length - read);
            if (n == 0)
            {
                throw new FormatException("The PNG's image data is shorter than its header declares.");
            }

            read += n;
        }

        // Reading exactly what the header declares, and no more, is what bounds the memory.
        return output;
    }

    private static byte[] Unfilter(byte[] filtered, int stride, int height)
    {
        var pixels = new byte[(long)stride * height];
        for (int row = 0; row < height; row++)
        {
            int source = row * (stride + 1);
            byte filter = filtered[source];
            source++;
            int target = row * stride;
            int above = target - stride;
            for (int i = 0; i < stride; i++)
            {
                int a = i >= BytesPerPixel ? pixels[target + i - BytesPerPixel] : 0;
                int b = row > 0 ? pixels[above + i] : 0;
                int c = row > 0 && i >= BytesPerPixel ? pixels[above + i - BytesPerPixel] : 0;
                int x = filtered[source + i];
                pixels[target + i] = filter switch
                {
                    0 => (byte)x,
                    1 => (byte)(x + a),
                    2 => (byte)(x + b),
                    3 => (byte)(x + ((a + b) >> 1)),
                    4 => (byte)(x + Paeth(a, b, c)),
                    _ => throw new FormatException($"The PNG uses the unknown row filter {filter}."),
                };
            }
        }

        return pixels;
    }

    /// <summary>PNG's Paeth predictor of a byte from its left, upper and upper-left neighbours.</summary>
    internal static int Paeth(int a, int b, int c)
    {
        int p = a + b - c;
        int pa = Math.Abs(p - a);
        int pb = Math.Abs(p - b);
        int pc = Math.Abs(p - c);
        return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    }
}

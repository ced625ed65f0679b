namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.IO;
using System.Text;

/// <summary>
/// Characters decoded from UTF-8 bytes as they are read, for Newtonsoft's JSON reader, which reads
/// only from text readers: no stream, no whole-message string, nothing buffered here beyond what
/// the reader asks for. Strict: bytes that are not UTF-8 are an error, not a U+FFFD. No byte order
/// mark is looked for: this reads the payloads of a frame already checked as UTF-8.
/// </summary>
internal sealed class Utf8TextReader : TextReader
{
    private static readonly UTF8Encoding Strict = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);
    private readonly Decoder decoder = Strict.GetDecoder();
    private ReadOnlyMemory<byte> rest;
    private readonly char[] one = new char[2];
    private int oneCount;
    private int oneAt;

    public Utf8TextReader(ReadOnlyMemory<byte> utf8)
    {
        rest = utf8;
    }

    /// <inheritdoc />
    public override int Read(char[] buffer, int index, int count) => Read(buffer.AsSpan(index, count));

    /// <inheritdoc />
    public override int Read(Span<char> buffer)
    {
        int copied = TakePending(buffer);
        if (copied > 0 || buffer.IsEmpty)
        {
            return copied;
        }

        // A span of one or two characters may be too small for the next character: decode into our own.
        if (buffer.Length < 2)
        {
            return Fill() ? TakePending(buffer) : 0;
        }

        return Decode(buffer);
    }

    /// <inheritdoc />
    public override int Peek() => oneAt < oneCount || Fill() ? one[oneAt] : -1;

    /// <inheritdoc />
    public override int Read() => oneAt < oneCount || Fill() ? one[oneAt++] : -1;

    private int TakePending(Span<char> buffer)
    {
        int n = Math.Min(oneCount - oneAt, buffer.Length);
        one.AsSpan(oneAt, n).CopyTo(buffer);
        oneAt += n;
        return n;
    }

    private bool Fill()
    {
        oneAt = 0;
        oneCount = Decode(one);
        return oneCount > 0;
    }

    private int Decode(Span<char> into)
    {
        int total = 0;
        while (total == 0 && !rest.IsEmpty)
        {
            decoder.Convert(rest.Span, into, flush: true, out int used, out int written, out _);
            rest = rest.Slice(used);
            total += written;
        }

        return total;
    }
}

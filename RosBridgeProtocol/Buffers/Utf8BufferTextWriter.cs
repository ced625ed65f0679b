namespace RosSharp.RosBridgeProtocol.Buffers;

using System;
using System.Buffers;
using System.IO;
using System.Text;

/// <summary>
/// A <see cref="TextWriter"/> that encodes straight into a <see cref="PooledBufferWriter"/> as
/// UTF-8, for Newtonsoft.Json, which writes only to text writers: no <see cref="MemoryStream"/>
/// to grow and copy out, no final array per message. Characters are gathered in a small rented
/// buffer first, since Newtonsoft writes most punctuation one character at a time. Strict, as the
/// serializer's stream writer was: a lone surrogate is an error, not a U+FFFD.
/// </summary>
internal sealed class Utf8BufferTextWriter : TextWriter
{
    private const int Chunk = 1024;
    private static readonly UTF8Encoding Strict = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);
    private readonly PooledBufferWriter output;
    private readonly Encoder encoder = Strict.GetEncoder();
    private char[] pending = ArrayPool<char>.Shared.Rent(Chunk);
    private int count;

    public Utf8BufferTextWriter(PooledBufferWriter output)
        : base(System.Globalization.CultureInfo.InvariantCulture)
    {
        this.output = output;
    }

    /// <inheritdoc />
    public override Encoding Encoding => Strict;

    /// <inheritdoc />
    public override void Write(char value)
    {
        if (count == pending.Length)
        {
            Encode(flush: false);
        }

        pending[count++] = value;
    }

    /// <inheritdoc />
    public override void Write(char[] buffer, int index, int length) => Write(buffer.AsSpan(index, length));

    /// <inheritdoc />
    public override void Write(string? value) => Write(value.AsSpan());

    /// <inheritdoc />
    public override void Write(ReadOnlySpan<char> buffer)
    {
        if (buffer.Length <= pending.Length - count)
        {
            buffer.CopyTo(pending.AsSpan(count));
            count += buffer.Length;
            return;
        }

        // A long run (a large string, base64 of a large array) is encoded where it is, not copied first.
        Encode(flush: false);
        Convert(buffer, flush: false);
    }

    /// <inheritdoc />
    public override void Flush() => Encode(flush: true);

    /// <summary>
    /// Writes <paramref name="bytes"/> as base64 straight into the buffer, after what is pending:
    /// the 4/3 of a large array goes in once, in UTF-8, never as characters.
    /// </summary>
    public void WriteBase64(ReadOnlySpan<byte> bytes)
    {
        Encode(flush: true);
        int length = System.Buffers.Text.Base64.GetMaxEncodedToUtf8Length(bytes.Length);
        System.Buffers.Text.Base64.EncodeToUtf8(bytes, output.GetSpan(length), out _, out int written);
        output.Advance(written);
    }

    protected override void Dispose(bool disposing)
    {
        if (disposing && pending.Length > 0)
        {
            Encode(flush: true);
            ArrayPool<char>.Shared.Return(pending);
            pending = Array.Empty<char>();
        }

        base.Dispose(disposing);
    }

    private void Encode(bool flush)
    {
        Convert(pending.AsSpan(0, count), flush);
        count = 0;
    }

    private void Convert(ReadOnlySpan<char> chars, bool flush)
    {
        // Without flush, a trailing high surrogate may stay in the encoder for the next call; with
        // it, whatever the encoder holds must come out too.
        bool completed;
        do
        {
            // At least room for one character's bytes; the rest of the buffer is used as it comes.
            Span<byte> into = output.GetSpan(Math.Min(chars.Length + 4, 1 << 16));
            encoder.Convert(chars, into, flush, out int used, out int written, out completed);
            output.Advance(written);
            chars = chars.Slice(used);
        }
        while (chars.Length > 0 || (flush && !completed));
    }
}

namespace RosSharp.RosBridgeProtocol.Buffers;

using System;
using System.Globalization;
using Newtonsoft.Json;
using RosSharp.RosBridgeProtocol.Buffers;

/// <summary>
/// Newtonsoft's JSON text writer over a <see cref="Utf8BufferTextWriter"/>, writing a byte array's
/// base64 straight into the UTF-8 buffer: Newtonsoft would pass it through the text writer as
/// characters, 76 at a time. The bytes written are the same (standard base64, in quotes).
/// </summary>
internal sealed class Utf8BufferJsonWriter : JsonTextWriter
{
    private readonly Utf8BufferTextWriter text;

    public Utf8BufferJsonWriter(Utf8BufferTextWriter text)
        : base(text)
    {
        this.text = text;
    }

    /// <inheritdoc />
    public override void WriteValue(byte[]? value)
    {
        if (value is null)
        {
            base.WriteValue(value);
            return;
        }

        // As a raw value, so the writer puts any comma before it and knows a value was written.
        WriteRawValue("\"");
        text.WriteBase64(value);
        WriteRaw("\"");
    }

    /// <summary>
    /// Writes <paramref name="value"/> (finite) in its shortest round-trip form, as
    /// <c>ToString("R")</c> writes it (the <see cref="float"/>'s when <paramref name="single"/>),
    /// formatted in place rather than into a string per number (a laser scan has two thousand of them).
    /// </summary>
    public void WriteRoundTrip(double value, bool single)
    {
        Span<char> chars = stackalloc char[32];
        int length;
        _ = single
            ? ((float)value).TryFormat(chars, out length, "R", CultureInfo.InvariantCulture)
            : value.TryFormat(chars, out length, "R", CultureInfo.InvariantCulture);
        WriteRawChars(chars.Slice(0, length));
    }

    /// <summary>
    /// Writes <paramref name="value"/> as <see cref="JsonStringLiteral.Quote"/> writes
    /// it; one that needs nothing escaped (most ids, topics and texts) goes in as it is, without
    /// first being copied into a quoted string of its own.
    /// </summary>
    public void WriteStringLiteral(string value)
    {
        if (!JsonStringLiteral.IsPlain(value))
        {
            WriteRawValue(JsonStringLiteral.Quote(value));
            return;
        }

        WriteRawValue("\"");
        WriteRaw(value);
        WriteRaw("\"");
    }

    // An empty raw value first, so the writer puts any comma before the characters and knows a value was written.
    private void WriteRawChars(ReadOnlySpan<char> chars)
    {
        WriteRawValue(string.Empty);
        text.Write(chars);
    }
}

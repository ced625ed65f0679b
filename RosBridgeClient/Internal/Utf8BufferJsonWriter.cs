namespace RosSharp.RosBridgeClient.Internal;

using Newtonsoft.Json;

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
}

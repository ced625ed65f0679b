namespace RosSharp.Bridge.Types;

using System;
using System.Runtime.InteropServices;
using System.Text.Json;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeProtocol.Buffers;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Writes a frame the bridge relays, <c>{"op":…,"a":"…"[,"b":"…"],"last":…}</c>: string fields,
/// then one JSON value taken from the frame that brought it, into a pooled buffer sized for it,
/// then one exact copy. No UTF-16 text of the value is made on the way.
/// </summary>
internal static class RelayedFrame
{
    /// <summary>Writes the value as it was received (a type the bridge does not know is relayed as sent).</summary>
    public static readonly Action<Utf8JsonWriter, JsonElement> AsReceived =
        static (writer, value) => writer.WriteRawValue(JsonMarshal.GetRawUtf8Value(value), skipInputValidation: true);

    /// <summary>
    /// The frame <paramref name="head"/> (the op and the first key, <c>{"op":"x","a":</c>),
    /// <paramref name="first"/> quoted, optionally <paramref name="secondKey"/> (<c>,"b":</c>) and
    /// <paramref name="second"/> quoted, <paramref name="valueKey"/> (<c>,"last":</c>), the value
    /// <paramref name="writeValue"/> writes from <paramref name="value"/>, and <c>}</c>.
    /// </summary>
    public static byte[] Write(
        byte[] head,
        string first,
        byte[]? secondKey,
        string? second,
        byte[] valueKey,
        JsonElement value,
        Action<Utf8JsonWriter, JsonElement> writeValue)
    {
        // Room for the value as received and the envelope: a conformed value is about its size.
        var buffer = new PooledBufferWriter(JsonMarshal.GetRawUtf8Value(value).Length + first.Length + (second?.Length ?? 0) + 96);
        try
        {
            // The envelope's parts go in as bytes; only the value is one writer's single value.
            // Strings are quoted as the serializer quotes every string (JsonStringLiteral), so
            // the frame is the same whichever way it was made.
            Append(buffer, head);
            AppendQuoted(buffer, first);
            if (secondKey is not null)
            {
                Append(buffer, secondKey);
                AppendQuoted(buffer, second!);
            }

            Append(buffer, valueKey);
            using (var writer = new Utf8JsonWriter(buffer, ShapeWriter.WriterOptions))
            {
                writeValue(writer, value);
            }

            Append(buffer, "}"u8);
            // Every byte is overwritten: no need to clear a large array first.
            byte[] frame = GC.AllocateUninitializedArray<byte>(buffer.WrittenSpan.Length);
            buffer.WrittenSpan.CopyTo(frame);
            return frame;
        }
        finally
        {
            buffer.Release();
        }
    }

    private static void AppendQuoted(PooledBufferWriter buffer, string text)
    {
        if (JsonStringLiteral.IsPlain(text))
        {
            // The literal is the text between quotes: no copy of it to quote.
            Span<byte> span = buffer.GetSpan(System.Text.Encoding.UTF8.GetMaxByteCount(text.Length) + 2);
            span[0] = (byte)'"';
            int written = System.Text.Encoding.UTF8.GetBytes(text, span[1..]);
            span[written + 1] = (byte)'"';
            buffer.Advance(written + 2);
            return;
        }

        string quoted = JsonStringLiteral.Quote(text);
        int length = System.Text.Encoding.UTF8.GetByteCount(quoted);
        buffer.Advance(System.Text.Encoding.UTF8.GetBytes(quoted, buffer.GetSpan(length)));
    }

    private static void Append(PooledBufferWriter buffer, ReadOnlySpan<byte> bytes)
    {
        bytes.CopyTo(buffer.GetSpan(bytes.Length));
        buffer.Advance(bytes.Length);
    }
}

namespace RosSharp.Bridge.Types;

using System;
using System.Runtime.InteropServices;
using System.Text.Json;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Writes the <c>publish</c> frame the bridge relays to subscribers,
/// <c>{"op":"publish","topic":…,"msg":…}</c>, byte for byte as the serializer writes a
/// <see cref="RosSharp.RosBridgeClient.Operations.Publication"/>, but from the <c>msg</c> as
/// parsed in the frame that brought it: into a pooled buffer sized for it, then one exact copy
/// that subscribers share. No UTF-16 text of the message is made on the way.
/// </summary>
internal static class PublishFrame
{
    private static readonly byte[] Head = "{\"op\":\"publish\",\"topic\":"u8.ToArray();
    private static readonly byte[] Msg = ",\"msg\":"u8.ToArray();

    /// <summary>The frame with <paramref name="message"/> as it was received (a type the bridge does not know is relayed as sent).</summary>
    public static byte[] Relay(string topic, JsonElement message) =>
        Write(topic, message, static (writer, msg) => writer.WriteRawValue(JsonMarshal.GetRawUtf8Value(msg), skipInputValidation: true));

    /// <summary>The frame with the message <paramref name="writeMessage"/> writes from <paramref name="message"/>.</summary>
    public static byte[] Write(string topic, JsonElement message, Action<Utf8JsonWriter, JsonElement> writeMessage)
    {
        // Room for the message as received and the envelope: the conformed message is about its size.
        var buffer = new PooledBufferWriter(JsonMarshal.GetRawUtf8Value(message).Length + topic.Length + 64);
        try
        {
            // The envelope's parts go in as bytes; only the message is one writer's single value.
            // The topic is quoted as the serializer quotes every string (JsonStringLiteral), so
            // the frame is the same whichever way it was made.
            Append(buffer, Head);
            Append(buffer, System.Text.Encoding.UTF8.GetBytes(JsonStringLiteral.Quote(topic)));
            Append(buffer, Msg);
            using (var writer = new Utf8JsonWriter(buffer, ShapeWriter.WriterOptions))
            {
                writeMessage(writer, message);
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

    private static void Append(PooledBufferWriter buffer, ReadOnlySpan<byte> bytes)
    {
        bytes.CopyTo(buffer.GetSpan(bytes.Length));
        buffer.Advance(bytes.Length);
    }
}

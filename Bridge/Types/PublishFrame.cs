namespace RosSharp.Bridge.Types;

using System;
using System.Text.Json;

/// <summary>
/// Writes the <c>publish</c> frame the bridge relays to subscribers,
/// <c>{"op":"publish","topic":…,"msg":…}</c>, byte for byte as the serializer writes a
/// <see cref="RosSharp.RosBridgeClient.Operations.Publication"/>, but from the <c>msg</c> as
/// parsed in the frame that brought it (see <see cref="RelayedFrame"/>).
/// </summary>
internal static class PublishFrame
{
    private static readonly byte[] Head = "{\"op\":\"publish\",\"topic\":"u8.ToArray();
    private static readonly byte[] Msg = ",\"msg\":"u8.ToArray();

    /// <summary>The frame with <paramref name="message"/> as it was received (a type the bridge does not know is relayed as sent).</summary>
    public static byte[] Relay(string topic, JsonElement message) => Write(topic, message, RelayedFrame.AsReceived);

    /// <summary>The frame with the message <paramref name="writeMessage"/> writes from <paramref name="message"/>.</summary>
    public static byte[] Write(string topic, JsonElement message, Action<Utf8JsonWriter, JsonElement> writeMessage) =>
        RelayedFrame.Write(Head, topic, null, null, Msg, message, writeMessage);
}

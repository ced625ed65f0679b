namespace RosSharp.RosBridgeClient.Protocols;

using System.Reflection;
using WebSocketSharp;

/// <summary>
/// A received websocket-sharp message's bytes, as the library received them. Its public
/// <see cref="MessageEventArgs.RawData"/> first decodes a text message whole into the string it
/// caches as <see cref="MessageEventArgs.Data"/>: a UTF-16 copy of every message (twice its size
/// in ASCII) that nothing here reads. The bytes are in a private field (websocket-sharp 1.0.1, the
/// version referenced), read directly; should a later version name it otherwise, the public
/// getter still serves, at its cost.
/// </summary>
internal static class WebSocketSharpMessage
{
    private static readonly FieldInfo? RawDataField =
        typeof(MessageEventArgs).GetField("_rawData", BindingFlags.Instance | BindingFlags.NonPublic) is { } field && field.FieldType == typeof(byte[]) ? field : null;

    /// <summary>Whether the bytes are read without the library's decode.</summary>
    public static bool Direct => RawDataField is not null;

    /// <summary>The bytes of <paramref name="message"/>, not copied.</summary>
    public static byte[] BytesOf(MessageEventArgs message) => RawDataField?.GetValue(message) as byte[] ?? message.RawData;
}

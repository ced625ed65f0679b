namespace RosSharp.RosBridgeClient.Actions.Core;

/// <summary>Copies of messages as they are now, for both dialects' engines to publish later while the caller reuses its object.</summary>
internal static class MessageCopy
{
    /// <summary>A copy of <paramref name="message"/> through <paramref name="socket"/>'s serializer: what will go on the wire is what it is now.</summary>
    public static T Of<T>(RosSocket socket, T message)
        where T : Message =>
        socket.Serializer.Deserialize<T>(socket.Serializer.Serialize(message));
}

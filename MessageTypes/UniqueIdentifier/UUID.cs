namespace RosSharp.RosBridgeClient.MessageTypes.UniqueIdentifier;

using RosSharp.RosBridgeClient;

/// <summary>A ROS 2 UUID.</summary>
public class UUID : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "unique_identifier_msgs/msg/UUID";

    /// <summary>Sixteen bytes (base64 on the wire).</summary>
    public byte[] uuid { get; set; } = new byte[16];
}

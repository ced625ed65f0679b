namespace RosSharp.RosBridgeClient;

using System;

/// <summary>
/// A message as rosbridge sends it for <c>compression: "cbor-raw"</c>: the ROS-serialized bytes of
/// the message, untouched, and the bridge's clock when it sent them. Subscribe with this type and
/// the topic's real type name:
/// <c>socket.Subscribe&lt;SerializedMessage&gt;("/camera", "sensor_msgs/Image", handler, compression: "cbor-raw")</c>.
/// </summary>
/// <remarks>
/// <para>
/// The bytes are in the wire format of the bridge's ROS: ROS 1 serialization (little-endian,
/// <c>uint32</c> length before each string and array) from a ROS 1 bridge, CDR with its 4-byte
/// encapsulation header from a ROS 2 bridge. Nothing here parses them; that needs the type's
/// layout, which a message class does not describe. Use cbor-raw to pass messages through, record
/// them, or parse them with a ROS serialization library.
/// </para>
/// <para>
/// The stamp is when the bridge sent the message, not a header stamp of the message: rosbridge
/// fills it from its clock (ROS time on ROS 1, the node's clock on ROS 2), in the fields
/// <c>secs</c> and <c>nsecs</c> on both.
/// </para>
/// </remarks>
public sealed class SerializedMessage : Message
{
    /// <summary>The ROS-serialized message (base64 in JSON, a CBOR byte string on the wire).</summary>
    public byte[] bytes { get; set; } = Array.Empty<byte>();

    /// <summary>The seconds of the bridge's clock when it sent the message.</summary>
    public long secs { get; set; }

    /// <summary>The nanoseconds past <see cref="secs"/>.</summary>
    public long nsecs { get; set; }
}

namespace RosSharp.RosBridgeClient.MessageTypes.Std;

using RosSharp.RosBridgeClient;

/// <summary>ROS 1 <c>std_msgs/Header</c> (with <c>seq</c>).</summary>
public class Header : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "std_msgs/Header";

    /// <summary>Sequence number.</summary>
    public uint seq { get; set; }

    /// <summary>Time stamp.</summary>
    public Time stamp { get; set; } = new Time();

    /// <summary>Coordinate frame.</summary>
    public string frame_id { get; set; } = "";
}

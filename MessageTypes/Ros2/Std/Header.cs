namespace RosSharp.RosBridgeClient.MessageTypes.Ros2.Std;

using RosSharp.RosBridgeClient;

/// <summary>ROS 2 <c>std_msgs/msg/Header</c> (no <c>seq</c>).</summary>
public class Header : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "std_msgs/msg/Header";

    /// <summary>Time stamp.</summary>
    public BuiltinInterfaces.Time stamp { get; set; } = new BuiltinInterfaces.Time();

    /// <summary>Coordinate frame.</summary>
    public string frame_id { get; set; } = "";
}

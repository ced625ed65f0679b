namespace RosSharp.RosBridgeClient.MessageTypes.Ros2.Std;

using RosSharp.RosBridgeClient;

/// <summary>ROS 2 <c>std_msgs/msg/String</c>.</summary>
public class String : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "std_msgs/msg/String";

    /// <summary>The text.</summary>
    public string data { get; set; } = "";
}

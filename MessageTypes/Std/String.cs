namespace RosSharp.RosBridgeClient.MessageTypes.Std;

using RosSharp.RosBridgeClient;

/// <summary>ROS 1 <c>std_msgs/String</c>.</summary>
public class String : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "std_msgs/String";

    /// <summary>The text.</summary>
    public string data { get; set; } = "";
}

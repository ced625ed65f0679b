namespace RosSharp.RosBridgeClient.MessageTypes.Std;

using RosSharp.RosBridgeClient;

/// <summary>ROS 1 <c>std_msgs/Int32</c>.</summary>
public class Int32 : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "std_msgs/Int32";

    /// <summary>The number.</summary>
    public int data { get; set; }
}

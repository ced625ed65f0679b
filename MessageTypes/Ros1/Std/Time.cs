namespace RosSharp.RosBridgeClient.MessageTypes.Std;

using RosSharp.RosBridgeClient;

/// <summary>ROS 1 time: seconds and nanoseconds since the epoch.</summary>
public class Time : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "std_msgs/Time";

    /// <summary>Whole seconds.</summary>
    public uint secs { get; set; }

    /// <summary>Nanoseconds past <see cref="secs"/>.</summary>
    public uint nsecs { get; set; }
}

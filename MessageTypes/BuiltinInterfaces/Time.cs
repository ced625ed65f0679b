namespace RosSharp.RosBridgeClient.MessageTypes.BuiltinInterfaces;

using RosSharp.RosBridgeClient;

/// <summary>ROS 2 time.</summary>
public class Time : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "builtin_interfaces/msg/Time";

    /// <summary>Whole seconds.</summary>
    public int sec { get; set; }

    /// <summary>Nanoseconds past <see cref="sec"/>.</summary>
    public uint nanosec { get; set; }
}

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

    /// <summary>Creates a zero time.</summary>
    public Time()
    {
    }

    /// <summary>Creates the time of <paramref name="secs"/> seconds and <paramref name="nsecs"/> nanoseconds.</summary>
    public Time(uint secs, uint nsecs)
    {
        this.secs = secs;
        this.nsecs = nsecs;
    }
}

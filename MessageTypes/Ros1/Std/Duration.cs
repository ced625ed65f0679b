namespace RosSharp.RosBridgeClient.MessageTypes.Std;

using RosSharp.RosBridgeClient;

/// <summary>ROS 1 duration.</summary>
public class Duration : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "std_msgs/Duration";

    /// <summary>Whole seconds.</summary>
    public int secs { get; set; }

    /// <summary>Nanoseconds past <see cref="secs"/>.</summary>
    public int nsecs { get; set; }

    /// <summary>Creates a zero duration.</summary>
    public Duration()
    {
    }

    /// <summary>Creates the duration of <paramref name="secs"/> seconds and <paramref name="nsecs"/> nanoseconds.</summary>
    public Duration(int secs, int nsecs)
    {
        this.secs = secs;
        this.nsecs = nsecs;
    }
}

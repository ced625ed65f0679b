namespace RosSharp.RosBridgeClient.MessageTypes.Actionlib;

using RosSharp.RosBridgeClient;

/// <summary>actionlib's goal identity.</summary>
public class GoalID : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "actionlib_msgs/GoalID";

    /// <summary>When the goal was sent; a cancel with a nonzero stamp cancels every goal stamped at or before it.</summary>
    public Std.Time stamp { get; set; } = new Std.Time();

    /// <summary>The goal's unique id; empty in a cancel means every goal.</summary>
    public string id { get; set; } = "";
}

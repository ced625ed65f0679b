namespace RosSharp.RosBridgeClient.MessageTypes.Actionlib;

using RosSharp.RosBridgeClient;

/// <summary>actionlib's status of one goal.</summary>
public class GoalStatus : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "actionlib_msgs/GoalStatus";

    /// <summary>Not yet processed by the server.</summary>
    public const byte PENDING = 0;

    /// <summary>Being processed by the server.</summary>
    public const byte ACTIVE = 1;

    /// <summary>Canceled after it started executing (terminal).</summary>
    public const byte PREEMPTED = 2;

    /// <summary>Achieved (terminal).</summary>
    public const byte SUCCEEDED = 3;

    /// <summary>Aborted by the server (terminal).</summary>
    public const byte ABORTED = 4;

    /// <summary>Refused without being processed (terminal).</summary>
    public const byte REJECTED = 5;

    /// <summary>Canceled after it started executing, not yet finished.</summary>
    public const byte PREEMPTING = 6;

    /// <summary>Canceled before it started executing, not yet confirmed.</summary>
    public const byte RECALLING = 7;

    /// <summary>Canceled before it started executing (terminal).</summary>
    public const byte RECALLED = 8;

    /// <summary>Client-side only: the server no longer reports the goal (terminal); never on the wire.</summary>
    public const byte LOST = 9;

    /// <summary>The goal.</summary>
    public GoalID goal_id { get; set; } = new GoalID();

    /// <summary>One of the constants above.</summary>
    public byte status { get; set; }

    /// <summary>Why the goal is in this state.</summary>
    public string text { get; set; } = "";
}

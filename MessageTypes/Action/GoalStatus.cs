namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>A ROS 2 goal's status.</summary>
public class GoalStatus : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_msgs/msg/GoalStatus";

    /// <summary>Unknown, or refused.</summary>
    public const sbyte STATUS_UNKNOWN = 0;

    /// <summary>Accepted, waiting to execute.</summary>
    public const sbyte STATUS_ACCEPTED = 1;

    /// <summary>Executing.</summary>
    public const sbyte STATUS_EXECUTING = 2;

    /// <summary>Asked to cancel, still running.</summary>
    public const sbyte STATUS_CANCELING = 3;

    /// <summary>Achieved (terminal).</summary>
    public const sbyte STATUS_SUCCEEDED = 4;

    /// <summary>Canceled (terminal).</summary>
    public const sbyte STATUS_CANCELED = 5;

    /// <summary>Aborted by the server (terminal).</summary>
    public const sbyte STATUS_ABORTED = 6;

    /// <summary>The goal.</summary>
    public GoalInfo goal_info { get; set; } = new GoalInfo();

    /// <summary>One of the constants above.</summary>
    public sbyte status { get; set; }
}

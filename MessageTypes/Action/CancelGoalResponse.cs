namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>The response of <c>action_msgs/srv/CancelGoal</c>.</summary>
public class CancelGoalResponse : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_msgs/srv/CancelGoal";

    /// <summary>The cancel was accepted.</summary>
    public const sbyte ERROR_NONE = 0;

    /// <summary>The server refused to cancel.</summary>
    public const sbyte ERROR_REJECTED = 1;

    /// <summary>No such goal.</summary>
    public const sbyte ERROR_UNKNOWN_GOAL_ID = 2;

    /// <summary>The goal had already ended.</summary>
    public const sbyte ERROR_GOAL_TERMINATED = 3;

    /// <summary>One of the constants above.</summary>
    public sbyte return_code { get; set; }

    /// <summary>The goals now canceling.</summary>
    public GoalInfo[] goals_canceling { get; set; } = System.Array.Empty<GoalInfo>();
}

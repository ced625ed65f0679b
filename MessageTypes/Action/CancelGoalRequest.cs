namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>The request of <c>action_msgs/srv/CancelGoal</c>.</summary>
public class CancelGoalRequest : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_msgs/srv/CancelGoal";

    /// <summary>The goal to cancel; a zero id and stamp cancel every goal.</summary>
    public GoalInfo goal_info { get; set; } = new GoalInfo();
}

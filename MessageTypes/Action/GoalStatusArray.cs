namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>The status of every goal a ROS 2 action server tracks.</summary>
public class GoalStatusArray : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_msgs/msg/GoalStatusArray";

    /// <summary>Every goal the server tracks.</summary>
    public GoalStatus[] status_list { get; set; } = System.Array.Empty<GoalStatus>();
}

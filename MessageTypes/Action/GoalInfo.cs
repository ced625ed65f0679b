namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>A ROS 2 goal's identity.</summary>
public class GoalInfo : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_msgs/msg/GoalInfo";

    /// <summary>The goal's id.</summary>
    public UniqueIdentifier.UUID goal_id { get; set; } = new UniqueIdentifier.UUID();

    /// <summary>When the server accepted the goal.</summary>
    public BuiltinInterfaces.Time stamp { get; set; } = new BuiltinInterfaces.Time();
}

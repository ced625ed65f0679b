namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>A ROS 2 goal as rosbridge's <c>send_action_goal</c> carries it, as ROS# shapes it.</summary>
public abstract class ActionGoal<TGoal> : Message
    where TGoal : Message, new()
{
    /// <summary>The action's name.</summary>
    public string action { get; set; } = "";

    /// <summary>The ROS 2 action type name.</summary>
    public string action_type { get; set; } = "";

    /// <summary>The goal.</summary>
    public TGoal args { get; set; } = new TGoal();

    /// <summary>Whether feedback is wanted.</summary>
    public bool feedback { get; set; } = true;

    /// <summary>The largest message the bridge sends unfragmented.</summary>
    public int fragment_size { get; set; } = int.MaxValue;

    /// <summary>Compression of messages to the sender.</summary>
    public string compression { get; set; } = "none";

    /// <summary>The goal's id, as rosbridge names it.</summary>
    public string id { get; set; } = "";
}

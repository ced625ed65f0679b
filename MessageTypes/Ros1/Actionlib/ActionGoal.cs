namespace RosSharp.RosBridgeClient.MessageTypes.Actionlib;

using RosSharp.RosBridgeClient;

/// <summary>An actionlib goal as it travels on <c>&lt;action&gt;/goal</c>.</summary>
public abstract class ActionGoal<TGoal> : Message
    where TGoal : Message, new()
{
    /// <summary>Header.</summary>
    public Std.Header header { get; set; } = new Std.Header();

    /// <summary>The goal's identity.</summary>
    public GoalID goal_id { get; set; } = new GoalID();

    /// <summary>The goal.</summary>
    public TGoal goal { get; set; } = new TGoal();
}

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

    /// <summary>Creates the message with each field at its default.</summary>
    protected ActionGoal()
    {
    }

    /// <summary>Creates the message with the header and goal id given and the rest at their defaults, as ROS#'s base constructor does for its generated subclasses.</summary>
    protected ActionGoal(Std.Header header, GoalID goal_id)
    {
        this.header = header;
        this.goal_id = goal_id;
    }
}

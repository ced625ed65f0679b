namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>A ROS 2 goal as rosbridge's <c>send_action_goal</c> carries it, as ROS# shapes it.</summary>
/// <remarks>
/// The members are ROS#'s, in its order, so that code written against ROS#'s wrappers compiles here.
/// <see cref="header"/> and <see cref="goalInfo"/> are ROS#'s own: rosbridge's operation has neither,
/// and RosSharp does not send them.
/// </remarks>
public abstract class ActionGoal<TGoal> : Message
    where TGoal : Message, new()
{
    /// <summary>ROS#'s header; not on rosbridge's wire.</summary>
    public Std.Header header { get; set; } = new Std.Header();

    /// <summary>ROS#'s goal info; not on rosbridge's wire (the goal's id is <see cref="id"/>).</summary>
    public GoalInfo goalInfo { get; set; } = new GoalInfo();

    /// <summary>The goal.</summary>
    public TGoal args { get; set; } = new TGoal();

    /// <summary>The goal's id, as rosbridge names it.</summary>
    public string id { get; set; } = "";

    /// <summary>The action's name.</summary>
    public string action { get; set; } = "";

    /// <summary>The ROS 2 action type name.</summary>
    public string action_type { get; set; } = "";

    /// <summary>Whether feedback is wanted.</summary>
    public bool feedback { get; set; } = true;

    /// <summary>The largest message the bridge sends unfragmented.</summary>
    public int fragment_size { get; set; } = int.MaxValue;

    /// <summary>Compression of messages to the sender.</summary>
    public string compression { get; set; } = "none";

    /// <summary>Creates the message with each field at its default.</summary>
    protected ActionGoal()
    {
    }

    /// <summary>Creates the message with the header and goal info given and the rest at their defaults, as ROS#'s base constructor does for its generated subclasses.</summary>
    protected ActionGoal(Std.Header header, GoalInfo goalInfo)
    {
        this.header = header;
        this.goalInfo = goalInfo;
    }
}

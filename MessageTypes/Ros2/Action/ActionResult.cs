namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>A ROS 2 result as rosbridge's <c>action_result</c> carries it.</summary>
/// <remarks>
/// The members are ROS#'s, in its order, so that code written against ROS#'s wrappers compiles here.
/// <see cref="header"/> and <see cref="goalStatus"/> are ROS#'s own: rosbridge's operation has neither
/// (the status code is <see cref="status"/>), and RosSharp does not send them.
/// </remarks>
public abstract class ActionResult<TResult> : Message
    where TResult : Message, new()
{
    /// <summary>ROS#'s header; not on rosbridge's wire.</summary>
    public Std.Header header { get; set; } = new Std.Header();

    /// <summary>The action's name.</summary>
    public string action { get; set; } = "";

    /// <summary>The result.</summary>
    public TResult values { get; set; } = new TResult();

    /// <summary>The terminal <see cref="GoalStatus"/> code.</summary>
    public sbyte status { get; set; }

    /// <summary>ROS#'s goal status; not on rosbridge's wire (the code is <see cref="status"/>).</summary>
    public GoalStatus goalStatus { get; set; } = new GoalStatus();

    /// <summary>rosbridge's flag: <c>true</c> when a result arrived (also canceled and aborted goals).</summary>
    public bool result { get; set; }

    /// <summary>The goal's id.</summary>
    public string id { get; set; } = "";

    /// <summary>Creates the message with each field at its default.</summary>
    protected ActionResult()
    {
    }

    /// <summary>Creates the message with the header, action, status, result flag and goal id given and the rest at their defaults, as ROS#'s base constructor does for its generated subclasses.</summary>
    protected ActionResult(Std.Header header, string action, sbyte status, bool result, string id)
    {
        this.header = header;
        this.action = action;
        this.status = status;
        this.result = result;
        this.id = id;
    }
}

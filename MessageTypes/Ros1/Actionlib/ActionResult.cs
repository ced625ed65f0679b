namespace RosSharp.RosBridgeClient.MessageTypes.Actionlib;

using RosSharp.RosBridgeClient;

/// <summary>An actionlib result as it travels on <c>&lt;action&gt;/result</c>.</summary>
public abstract class ActionResult<TResult> : Message
    where TResult : Message, new()
{
    /// <summary>Header.</summary>
    public Std.Header header { get; set; } = new Std.Header();

    /// <summary>The goal and its terminal status.</summary>
    public GoalStatus status { get; set; } = new GoalStatus();

    /// <summary>The result.</summary>
    public TResult result { get; set; } = new TResult();

    /// <summary>Creates the message with each field at its default.</summary>
    protected ActionResult()
    {
    }

    /// <summary>Creates the message with the header and status given and the rest at their defaults, as ROS#'s base constructor does for its generated subclasses.</summary>
    protected ActionResult(Std.Header header, GoalStatus status)
    {
        this.header = header;
        this.status = status;
    }
}

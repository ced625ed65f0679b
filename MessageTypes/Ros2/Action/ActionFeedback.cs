namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>A ROS 2 feedback as rosbridge's <c>action_feedback</c> carries it.</summary>
/// <remarks>
/// The members are ROS#'s, in its order, so that code written against ROS#'s wrappers compiles here.
/// <see cref="header"/> is ROS#'s own: rosbridge's operation has none, and RosSharp does not send it.
/// </remarks>
public abstract class ActionFeedback<TFeedback> : Message
    where TFeedback : Message, new()
{
    /// <summary>ROS#'s header; not on rosbridge's wire.</summary>
    public Std.Header header { get; set; } = new Std.Header();

    /// <summary>The feedback.</summary>
    public TFeedback values { get; set; } = new TFeedback();

    /// <summary>The goal's id.</summary>
    public string id { get; set; } = "";

    /// <summary>The action's name.</summary>
    public string action { get; set; } = "";

    /// <summary>Creates the message with each field at its default.</summary>
    protected ActionFeedback()
    {
    }

    /// <summary>Creates the message with the header, action and goal id given and the rest at their defaults, as ROS#'s base constructor does for its generated subclasses.</summary>
    protected ActionFeedback(Std.Header header, string action, string id)
    {
        this.header = header;
        this.action = action;
        this.id = id;
    }
}

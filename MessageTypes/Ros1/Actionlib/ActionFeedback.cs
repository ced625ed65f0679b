namespace RosSharp.RosBridgeClient.MessageTypes.Actionlib;

using RosSharp.RosBridgeClient;

/// <summary>An actionlib feedback as it travels on <c>&lt;action&gt;/feedback</c>.</summary>
public abstract class ActionFeedback<TFeedback> : Message
    where TFeedback : Message, new()
{
    /// <summary>Header.</summary>
    public Std.Header header { get; set; } = new Std.Header();

    /// <summary>The goal and its current status.</summary>
    public GoalStatus status { get; set; } = new GoalStatus();

    /// <summary>The feedback.</summary>
    public TFeedback feedback { get; set; } = new TFeedback();

    /// <summary>Creates the message with each field at its default.</summary>
    protected ActionFeedback()
    {
    }

    /// <summary>Creates the message with the header and status given and the rest at their defaults, as ROS#'s base constructor does for its generated subclasses.</summary>
    protected ActionFeedback(Std.Header header, GoalStatus status)
    {
        this.header = header;
        this.status = status;
    }
}

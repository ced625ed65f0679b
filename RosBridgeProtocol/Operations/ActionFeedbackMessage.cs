namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>action_feedback</c> operation: feedback of a running ROS 2 goal.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ActionFeedbackMessage
{
    /// <summary>The operation's name on the wire, <c>action_feedback</c>.</summary>
    public string op => "action_feedback";

    /// <summary>The goal's id.</summary>
    public string id { get; set; } = "";

    /// <summary>The action.</summary>
    public string action { get; set; } = "";

    /// <summary>The feedback.</summary>
    public object? values { get; set; }
}
#pragma warning restore CA1707, IDE1006

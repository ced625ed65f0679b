namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>cancel_action_goal</c> operation: asks for a ROS 2 goal to be canceled.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ActionCancelRequest
{
    /// <summary>The operation's name on the wire, <c>cancel_action_goal</c>.</summary>
    public string op => "cancel_action_goal";

    /// <summary>The goal's id.</summary>
    public string id { get; set; } = "";

    /// <summary>The action.</summary>
    public string action { get; set; } = "";
}
#pragma warning restore CA1707, IDE1006

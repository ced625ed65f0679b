namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>send_action_goal</c> operation: sends a goal to a ROS 2 action.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ActionGoalRequest
{
    /// <summary>The operation's name on the wire, <c>send_action_goal</c>.</summary>
    public string op => "send_action_goal";

    /// <summary>Names the goal: every feedback and the result carry it, and a cancel repeats it.</summary>
    public string id { get; set; } = "";

    /// <summary>The action.</summary>
    public string action { get; set; } = "";

    /// <summary>The ROS 2 action type name.</summary>
    public string action_type { get; set; } = "";

    /// <summary>The goal.</summary>
    public object? args { get; set; }

    /// <summary>Whether feedback messages are wanted (rosbridge's default is false).</summary>
    public bool feedback { get; set; }

    /// <summary>The largest message the bridge sends unfragmented.</summary>
    public int? fragment_size { get; set; }

    /// <summary>The compression of messages to the sender.</summary>
    public string? compression { get; set; }
}
#pragma warning restore CA1707, IDE1006

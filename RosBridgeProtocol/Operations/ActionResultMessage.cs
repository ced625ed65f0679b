namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>action_result</c> operation: the end of a ROS 2 goal.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ActionResultMessage
{
    /// <summary>The operation's name on the wire, <c>action_result</c>.</summary>
    public string op => "action_result";

    /// <summary>The goal's id.</summary>
    public string id { get; set; } = "";

    /// <summary>The action.</summary>
    public string action { get; set; } = "";

    /// <summary>
    /// The result object. From an advertiser it is an object or absent (rosbridge drops anything
    /// else); from a bridge, an error text when it refused the goal (<see cref="result"/> false, status 0).
    /// </summary>
    public object? values { get; set; }

    /// <summary>The terminal <c>action_msgs/GoalStatus</c> code.</summary>
    public int status { get; set; }

    /// <summary>Whether a result arrived (true also for canceled and aborted goals).</summary>
    public bool result { get; set; }
}
#pragma warning restore CA1707, IDE1006

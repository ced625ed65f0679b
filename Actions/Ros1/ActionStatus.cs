namespace RosSharp.RosBridgeClient.Actionlib;

using RosSharp.RosBridgeClient.MessageTypes.Actionlib;

/// <summary>The states of an actionlib goal, as <see cref="GoalStatus"/> numbers them, plus <see cref="NO_GOAL"/>.</summary>
public enum ActionStatus
{
    /// <summary>No goal yet (never on the wire).</summary>
    NO_GOAL = -1,

    /// <summary>Not yet processed by the server.</summary>
    PENDING = GoalStatus.PENDING,

    /// <summary>Being processed by the server.</summary>
    ACTIVE = GoalStatus.ACTIVE,

    /// <summary>Canceled after it started executing (terminal).</summary>
    PREEMPTED = GoalStatus.PREEMPTED,

    /// <summary>Achieved (terminal).</summary>
    SUCCEEDED = GoalStatus.SUCCEEDED,

    /// <summary>Aborted by the server (terminal).</summary>
    ABORTED = GoalStatus.ABORTED,

    /// <summary>Refused without being processed (terminal).</summary>
    REJECTED = GoalStatus.REJECTED,

    /// <summary>Canceled after it started executing, not yet finished.</summary>
    PREEMPTING = GoalStatus.PREEMPTING,

    /// <summary>Canceled before it started executing, not yet confirmed.</summary>
    RECALLING = GoalStatus.RECALLING,

    /// <summary>Canceled before it started executing (terminal).</summary>
    RECALLED = GoalStatus.RECALLED,

    /// <summary>The server no longer reports the goal (terminal, client-side only).</summary>
    LOST = GoalStatus.LOST,
}

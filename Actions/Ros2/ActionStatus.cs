namespace RosSharp.RosBridgeClient.Actionlib;

using RosSharp.RosBridgeClient.MessageTypes.Action;

/// <summary>The states of a ROS 2 goal, as <see cref="GoalStatus"/> numbers them, plus <see cref="STATUS_NO_GOAL"/>.</summary>
public enum ActionStatus
{
    /// <summary>No goal yet (never on the wire).</summary>
    STATUS_NO_GOAL = -1,

    /// <summary>Unknown, or refused.</summary>
    STATUS_UNKNOWN = GoalStatus.STATUS_UNKNOWN,

    /// <summary>Accepted, waiting to execute.</summary>
    STATUS_ACCEPTED = GoalStatus.STATUS_ACCEPTED,

    /// <summary>Executing.</summary>
    STATUS_EXECUTING = GoalStatus.STATUS_EXECUTING,

    /// <summary>Asked to cancel, still running.</summary>
    STATUS_CANCELING = GoalStatus.STATUS_CANCELING,

    /// <summary>Achieved (terminal).</summary>
    STATUS_SUCCEEDED = GoalStatus.STATUS_SUCCEEDED,

    /// <summary>Canceled (terminal).</summary>
    STATUS_CANCELED = GoalStatus.STATUS_CANCELED,

    /// <summary>Aborted by the server (terminal).</summary>
    STATUS_ABORTED = GoalStatus.STATUS_ABORTED,
}

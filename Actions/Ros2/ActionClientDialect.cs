namespace RosSharp.RosBridgeClient.Actions.Ros2;

using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// rosbridge's ROS 2 action operations as a client's engine sees them: no acceptance and no
/// status reports, so a feedback means executing and a cancel sent means canceling; a goal the
/// client cannot follow to its end (a drop, disposal) ends aborted.
/// </summary>
internal static class ActionClientDialect
{
    public static ClientDialect<ActionStatus> Instance { get; } = new()
    {
        Initial = ActionStatus.STATUS_UNKNOWN,
        IsTerminal = GoalTransitions.IsTerminal,
        CanReach = GoalTransitions.CanReach,
        Lost = ActionStatus.STATUS_ABORTED,
        Recalled = ActionStatus.STATUS_CANCELED,
        CancelRequested = ActionStatus.STATUS_CANCELING,
        FeedbackImplies = ActionStatus.STATUS_EXECUTING,
        WaitsForServer = false,

        // The wire has made the socket's answer an end already (see ActionClientWire.EndOf).
        EndOfResult = static (status, text) => (status, text),
    };
}

namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System.Collections.Generic;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>ROS 2 server goals as the server core sees them: <see cref="GoalTransitions"/> and the events the core fires itself.</summary>
internal static class ActionServerDialect
{
    private static readonly GoalEvent[] Reject = { GoalEvent.Reject };
    private static readonly GoalEvent[] Abort = { GoalEvent.Abort };

    // Accepted but not executing: the only way out is through canceling.
    private static readonly GoalEvent[] CancelAccepted = { GoalEvent.CancelRequest, GoalEvent.Canceled };

    public static ServerDialect<ActionStatus, GoalEvent> Instance { get; } = new()
    {
        Table = GoalTransitions.Table,
        Initial = ActionStatus.STATUS_UNKNOWN,
        IsTerminal = GoalTransitions.IsTerminal,
        TakesFeedback = status => status is ActionStatus.STATUS_EXECUTING or ActionStatus.STATUS_CANCELING,
        CancelRequest = GoalEvent.CancelRequest,
        Canceled = GoalEvent.Canceled,
        Succeed = GoalEvent.Succeed,
        Abort = GoalEvent.Abort,
        Reject = GoalEvent.Reject,
        Start = new[] { GoalEvent.Accept, GoalEvent.Execute },

        // Canceled before anyone started it: accepted, canceling, canceled, as rcl_action allows.
        CancelUnhanded = new[] { GoalEvent.Accept, GoalEvent.CancelRequest, GoalEvent.Canceled },
        // No status of its own (rosbridge carries a goal's status with its feedback and result),
        // so the server core gets none: it forgets a goal as it ends, and a cancel for an unknown
        // id is late, not early (goal and cancel travel on one connection, in order).
        EndOnDrop = EndOnDrop,
    };

    private static IReadOnlyList<GoalEvent> EndOnDrop(ActionStatus status) => status switch
    {
        ActionStatus.STATUS_UNKNOWN => Reject,
        ActionStatus.STATUS_ACCEPTED => CancelAccepted,
        _ => Abort,
    };
}

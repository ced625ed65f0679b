namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System.Collections.Generic;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// The ROS 2 goal state machine of <c>action_msgs</c>, as rcl_action defines it, plus the
/// decision that precedes it: a goal that has arrived is <see cref="ActionStatus.STATUS_UNKNOWN"/>
/// until the server accepts it, or rejects it — which rosbridge reports as aborted.
/// </summary>
internal static class GoalTransitions
{
    public static IReadOnlyDictionary<(ActionStatus From, GoalEvent Event), ActionStatus> Table { get; } =
        new Dictionary<(ActionStatus, GoalEvent), ActionStatus>
        {
            [(ActionStatus.STATUS_UNKNOWN, GoalEvent.Accept)] = ActionStatus.STATUS_ACCEPTED,
            [(ActionStatus.STATUS_UNKNOWN, GoalEvent.Reject)] = ActionStatus.STATUS_ABORTED,
            [(ActionStatus.STATUS_ACCEPTED, GoalEvent.Execute)] = ActionStatus.STATUS_EXECUTING,
            [(ActionStatus.STATUS_ACCEPTED, GoalEvent.CancelRequest)] = ActionStatus.STATUS_CANCELING,
            [(ActionStatus.STATUS_EXECUTING, GoalEvent.Succeed)] = ActionStatus.STATUS_SUCCEEDED,
            [(ActionStatus.STATUS_EXECUTING, GoalEvent.Abort)] = ActionStatus.STATUS_ABORTED,
            [(ActionStatus.STATUS_EXECUTING, GoalEvent.CancelRequest)] = ActionStatus.STATUS_CANCELING,
            [(ActionStatus.STATUS_CANCELING, GoalEvent.Canceled)] = ActionStatus.STATUS_CANCELED,
            [(ActionStatus.STATUS_CANCELING, GoalEvent.Succeed)] = ActionStatus.STATUS_SUCCEEDED,
            [(ActionStatus.STATUS_CANCELING, GoalEvent.Abort)] = ActionStatus.STATUS_ABORTED,
        };

    // A goal's feedback and a cancel marked here may be seen out of order; the client keeps the newer.
    private static readonly HashSet<(ActionStatus From, ActionStatus To)> Reachable = StateReach.Closure(Table);

    /// <summary>Whether a goal in <paramref name="from"/> can later be in <paramref name="to"/> (in one step or several).</summary>
    public static bool CanReach(ActionStatus from, ActionStatus to) => Reachable.Contains((from, to));

    public static bool IsTerminal(ActionStatus status) =>
        status is ActionStatus.STATUS_SUCCEEDED or ActionStatus.STATUS_CANCELED or ActionStatus.STATUS_ABORTED;
}

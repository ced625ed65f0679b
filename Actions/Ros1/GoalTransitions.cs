namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System.Collections.Generic;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// actionlib's server-side goal state machine, as its <c>ServerGoalHandle</c> enforces it. A goal
/// starts <see cref="ActionStatus.PENDING"/>; the five terminal states have no way out.
/// </summary>
internal static class GoalTransitions
{
    public static IReadOnlyDictionary<(ActionStatus From, GoalEvent Event), ActionStatus> Table { get; } =
        new Dictionary<(ActionStatus, GoalEvent), ActionStatus>
        {
            [(ActionStatus.PENDING, GoalEvent.Accept)] = ActionStatus.ACTIVE,
            [(ActionStatus.PENDING, GoalEvent.Reject)] = ActionStatus.REJECTED,
            [(ActionStatus.PENDING, GoalEvent.CancelRequest)] = ActionStatus.RECALLING,
            [(ActionStatus.PENDING, GoalEvent.Canceled)] = ActionStatus.RECALLED,
            [(ActionStatus.RECALLING, GoalEvent.Accept)] = ActionStatus.PREEMPTING,
            [(ActionStatus.RECALLING, GoalEvent.Reject)] = ActionStatus.REJECTED,
            [(ActionStatus.RECALLING, GoalEvent.Canceled)] = ActionStatus.RECALLED,
            [(ActionStatus.ACTIVE, GoalEvent.Succeed)] = ActionStatus.SUCCEEDED,
            [(ActionStatus.ACTIVE, GoalEvent.Abort)] = ActionStatus.ABORTED,
            [(ActionStatus.ACTIVE, GoalEvent.CancelRequest)] = ActionStatus.PREEMPTING,
            [(ActionStatus.ACTIVE, GoalEvent.Canceled)] = ActionStatus.PREEMPTED,
            [(ActionStatus.PREEMPTING, GoalEvent.Succeed)] = ActionStatus.SUCCEEDED,
            [(ActionStatus.PREEMPTING, GoalEvent.Abort)] = ActionStatus.ABORTED,
            [(ActionStatus.PREEMPTING, GoalEvent.Canceled)] = ActionStatus.PREEMPTED,
        };

    // Statuses travel on separate topics whose handlers may run out of order; a client uses this
    // to tell an older report (unreachable from what it knows) from a newer one.
    private static readonly HashSet<(ActionStatus From, ActionStatus To)> Reachable = StateReach.Closure(Table);

    public static bool IsTerminal(ActionStatus status) =>
        status is ActionStatus.PREEMPTED or ActionStatus.SUCCEEDED or ActionStatus.ABORTED
            or ActionStatus.REJECTED or ActionStatus.RECALLED or ActionStatus.LOST;

    /// <summary>The event that leads from <paramref name="from"/> to <paramref name="to"/>, if one does.</summary>
    public static bool TryFindEvent(ActionStatus from, ActionStatus to, out GoalEvent trigger)
    {
        foreach (KeyValuePair<(ActionStatus From, GoalEvent Event), ActionStatus> edge in Table)
        {
            if (edge.Key.From == from && edge.Value == to)
            {
                trigger = edge.Key.Event;
                return true;
            }
        }

        trigger = default;
        return false;
    }

    /// <summary>Whether a goal in <paramref name="from"/> can later be in <paramref name="to"/> (in one step or several).</summary>
    public static bool CanReach(ActionStatus from, ActionStatus to) => Reachable.Contains((from, to));
}

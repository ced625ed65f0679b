namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>actionlib's server goals as the server core sees them: <see cref="GoalTransitions"/> and the events the core fires itself.</summary>
internal static class ActionServerDialect
{
    private static readonly GoalEvent[] Reject = { GoalEvent.Reject };
    private static readonly GoalEvent[] Abort = { GoalEvent.Abort };

    public static ServerDialect<ActionStatus, GoalEvent> Instance { get; } = new()
    {
        Table = GoalTransitions.Table,
        Initial = ActionStatus.PENDING,
        IsTerminal = GoalTransitions.IsTerminal,
        TakesFeedback = status => status is ActionStatus.ACTIVE or ActionStatus.PREEMPTING,
        CancelRequest = GoalEvent.CancelRequest,
        Canceled = GoalEvent.Canceled,
        Succeed = GoalEvent.Succeed,
        Abort = GoalEvent.Abort,
        Reject = GoalEvent.Reject,
        Start = new[] { GoalEvent.Accept },
        CancelUnhanded = new[] { GoalEvent.Canceled },

        // A goal never taken on is rejected, one taken on is aborted.
        EndOnDrop = status => status is ActionStatus.PENDING or ActionStatus.RECALLING ? Reject : Abort,
    };

    /// <summary>A ROS 1 stamp as the core orders stamps: nanoseconds since the epoch.</summary>
    public static long Nanoseconds(MessageTypes.Std.Time? stamp) =>
        stamp is null ? 0 : (stamp.secs * 1_000_000_000L) + stamp.nsecs;

    public static MessageTypes.Std.Time Stamp(long nanoseconds) =>
        new() { secs = (uint)(nanoseconds / 1_000_000_000L), nsecs = (uint)(nanoseconds % 1_000_000_000L) };

    public static MessageTypes.Std.Time Now(TimeProvider time) => RosTime.From(time.GetUtcNow().UtcDateTime);
}

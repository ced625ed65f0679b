namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// How an actionlib goal ended. The ROS 2 <c>GoalResult</c> has the same members; each is
/// <c>null</c> where its dialect has no such thing.
/// </summary>
/// <typeparam name="TResult">The result message type.</typeparam>
/// <param name="Status">
/// The terminal status: <see cref="ActionStatus.SUCCEEDED"/>, <see cref="ActionStatus.ABORTED"/>,
/// <see cref="ActionStatus.PREEMPTED"/>, <see cref="ActionStatus.RECALLED"/>,
/// <see cref="ActionStatus.REJECTED"/>, or <see cref="ActionStatus.LOST"/> when the client could
/// not learn the end (no server, a lost connection, a server that dropped the goal).
/// </param>
/// <param name="Result">The result message the server sent, also for canceled and aborted goals; <c>null</c> when none arrived.</param>
/// <param name="StatusText">
/// The server's text for the end, as its status carries it (empty when it gave none), or the
/// client's reason for <see cref="ActionStatus.LOST"/>; never <c>null</c> in ROS 1.
/// </param>
public sealed record GoalResult<TResult>(ActionStatus Status, TResult? Result, string? StatusText) : IGoalResult<TResult>
    where TResult : class
{
    /// <summary>The end in words both dialects share: preempted and recalled are <see cref="GoalOutcome.Canceled"/>.</summary>
    public GoalOutcome Outcome => NeutralStatus.Outcome(Status);

    /// <inheritdoc />
    Enum IGoalResult<TResult>.DialectStatus => Status;

    /// <summary>Whether the goal succeeded.</summary>
    public bool Succeeded => Status == ActionStatus.SUCCEEDED;

    /// <summary>Why the goal did not succeed, when a reason was given (the <see cref="StatusText"/> of any other end); <c>null</c> when it succeeded or no reason came.</summary>
    public string? Error => Succeeded || string.IsNullOrEmpty(StatusText) ? null : StatusText;

    /// <summary>The former name of <see cref="StatusText"/>.</summary>
    [Obsolete("Use StatusText, or Error for why the goal did not succeed; both dialects have them.")]
    public string Text => StatusText ?? "";
}

namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// How a ROS 2 goal ended. The ROS 1 <c>GoalResult</c> has the same members; each is
/// <c>null</c> where its dialect has no such thing.
/// </summary>
/// <typeparam name="TResult">The result message type.</typeparam>
/// <param name="Status">The terminal status: succeeded, canceled or aborted (a refused goal, or a lost connection, ends as aborted).</param>
/// <param name="Result">The result message, when the server sent one (also for canceled and most aborted goals).</param>
/// <param name="Error">Why the goal failed, when it did: the bridge's or server's text, or the connection's end.</param>
public sealed record GoalResult<TResult>(ActionStatus Status, TResult? Result, string? Error) : IGoalResult<TResult>
    where TResult : class
{
    /// <summary>The end in words both dialects share.</summary>
    public GoalOutcome Outcome => NeutralStatus.Outcome(Status);

    /// <inheritdoc />
    Enum IGoalResult<TResult>.DialectStatus => Status;

    /// <summary>Whether the goal succeeded.</summary>
    public bool Succeeded => Status == ActionStatus.STATUS_SUCCEEDED;

    /// <summary>Always <c>null</c>: a ROS 2 goal's status, as rosbridge's action operations carry it, has no text (ROS 1's has).</summary>
#pragma warning disable CA1822 // An instance member, so both dialects' results have the same shape.
    public string? StatusText => null;
#pragma warning restore CA1822
}

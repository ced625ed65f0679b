namespace RosSharp.RosBridgeClient.Actions.Ros1;

using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>How an actionlib goal ended.</summary>
/// <typeparam name="TResult">The result message type.</typeparam>
/// <param name="Status">
/// The terminal status: <see cref="ActionStatus.SUCCEEDED"/>, <see cref="ActionStatus.ABORTED"/>,
/// <see cref="ActionStatus.PREEMPTED"/>, <see cref="ActionStatus.RECALLED"/>,
/// <see cref="ActionStatus.REJECTED"/>, or <see cref="ActionStatus.LOST"/> when the client could
/// not learn the end (no server, a lost connection, a server that dropped the goal).
/// </param>
/// <param name="Result">The result message the server sent, also for canceled and aborted goals; <c>null</c> when none arrived.</param>
/// <param name="Text">The server's text for the end, or the client's reason for <see cref="ActionStatus.LOST"/>.</param>
public sealed record GoalResult<TResult>(ActionStatus Status, TResult? Result, string Text)
    where TResult : class
{
    /// <summary>Whether the goal succeeded.</summary>
    public bool Succeeded => Status == ActionStatus.SUCCEEDED;
}

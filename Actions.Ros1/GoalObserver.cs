namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// What one goal's owner hears, in order, on that goal's own queue (never on the socket's
/// receive loop): each new status, each feedback with its envelope, and the end — with the
/// result's envelope when the server sent one.
/// </summary>
internal sealed class GoalObserver<TFeedback, TResult>
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    public Action<GoalHandle<TFeedback, TResult>, ActionStatus, string>? Status { get; init; }

    public Action<GoalHandle<TFeedback, TResult>, WireFeedback<TFeedback>>? Feedback { get; init; }

    public Action<GoalHandle<TFeedback, TResult>, WireResult<TResult>?, GoalResult<TResult>>? Result { get; init; }
}

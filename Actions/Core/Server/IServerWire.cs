namespace RosSharp.RosBridgeClient.Actions.Core;

using System;

/// <summary>
/// How a server core's publications leave in one dialect. The core calls it from its owner loop
/// only, in the order the publications are to reach clients, so an implementation must not block
/// on user code; a failure to send is the implementation's to log.
/// </summary>
internal interface IServerWire<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    /// <summary>The result of a goal that has reached the terminal <paramref name="status"/>; <paramref name="result"/> is <c>null</c> when none was given.</summary>
    void PublishResult(ServerGoal<TState, TEvent> goal, TState status, object? result);

    /// <summary>Feedback of a goal, with the state it is in as the feedback leaves.</summary>
    void PublishFeedback(ServerGoal<TState, TEvent> goal, TState status, object feedback);
}

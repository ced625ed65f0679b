namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Collections.Generic;

/// <summary>
/// How a server core's publications leave in one dialect. The core calls it from its owner loop
/// only, in the order the publications are to reach clients, so an implementation must not block
/// on user code; a failure to send is the implementation's to log.
/// </summary>
internal interface IServerWire<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    /// <summary>Whether a status array would reach anyone now (not while reconnecting: it would only crowd out results).</summary>
    bool CanPublishStatus { get; }

    /// <summary>The result of a goal that has reached the terminal <paramref name="status"/>; <paramref name="result"/> is <c>null</c> when none was given.</summary>
    void PublishResult(ServerGoal<TState, TEvent> goal, TState status, object? result);

    /// <summary>Feedback of a goal, with the state it is in as the feedback leaves.</summary>
    void PublishFeedback(ServerGoal<TState, TEvent> goal, TState status, object feedback);

    /// <summary>The status array: every goal listed, and every cancel remembered for a goal not yet seen.</summary>
    void PublishStatus(IReadOnlyList<ServerGoal<TState, TEvent>> goals, IReadOnlyList<RememberedCancel> remembered);
}

/// <summary>A cancel for a goal not seen yet: its id, its stamp (nanoseconds since the epoch) and when (the core's clock) it came.</summary>
internal sealed record RememberedCancel(string Id, long Stamp, long At);

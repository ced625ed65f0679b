namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Collections.Generic;
using RosSharp.RosBridgeClient.Actions.Core;

/// <summary>How actionlib's status array leaves: called from the server core's owner loop only, as its <see cref="IServerWire{TState, TEvent}"/> is.</summary>
internal interface IStatusArrayWire<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    /// <summary>Whether a status array would reach anyone now (not while reconnecting: it would only crowd out results).</summary>
    bool CanPublishStatus { get; }

    /// <summary>The status array: every goal listed, and every cancel remembered for a goal not yet seen.</summary>
    void PublishStatus(IReadOnlyList<ServerGoal<TState, TEvent>> goals, IReadOnlyList<RememberedCancel> remembered);
}

namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Collections.Generic;

/// <summary>What a server core lends its <see cref="IServerStatus{TState, TEvent}"/>: the goal table, the clock, and its loop.</summary>
internal interface IServerStatusHost<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    /// <summary>Every goal in the table, in arrival order, ended ones included while kept; read on the loop only.</summary>
    IReadOnlyList<ServerGoal<TState, TEvent>> Goals { get; }

    /// <summary>The core's clock.</summary>
    TimeProvider Time { get; }

    /// <summary>Runs <paramref name="onLoop"/> on the owner loop, in order with its events; <c>false</c> once the loop has ended.</summary>
    bool Post(Action onLoop);

    /// <summary>Removes from the table, in one pass, every goal <paramref name="expired"/> picks; on the loop only.</summary>
    void Forget(Predicate<ServerGoal<TState, TEvent>> expired);
}

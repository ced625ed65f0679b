namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Collections.Generic;

/// <summary>
/// What a server core needs to know of one dialect's goals: its transition table and the events
/// the core itself fires. Everything else a dialect differs in goes through its wire, and what it
/// publishes about its goals besides results and feedback through its <see cref="IServerStatus{TState, TEvent}"/>.
/// </summary>
internal sealed class ServerDialect<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    /// <summary>The server-side transition table, the dialect's <c>GoalTransitions.Table</c>.</summary>
    public IReadOnlyDictionary<(TState From, TEvent Event), TState> Table { get; init; } = default!;

    /// <summary>The state of a goal that has just arrived.</summary>
    public TState Initial { get; init; } = default!;

    /// <summary>The states a goal never leaves; reaching one publishes its result.</summary>
    public Func<TState, bool> IsTerminal { get; init; } = default!;

    /// <summary>The states in which a goal may publish feedback.</summary>
    public Func<TState, bool> TakesFeedback { get; init; } = default!;

    /// <summary>A client's cancel.</summary>
    public TEvent CancelRequest { get; init; } = default!;

    /// <summary>The server's confirmation of a cancel.</summary>
    public TEvent Canceled { get; init; } = default!;

    /// <summary>Succeeding.</summary>
    public TEvent Succeed { get; init; } = default!;

    /// <summary>Aborting.</summary>
    public TEvent Abort { get; init; } = default!;

    /// <summary>Refusing a goal before taking it on.</summary>
    public TEvent Reject { get; init; } = default!;

    /// <summary>What takes a goal on for its execute delegate (ROS 1: accept; ROS 2: accept and execute).</summary>
    public IReadOnlyList<TEvent> Start { get; init; } = default!;

    /// <summary>What ends, as canceled, a goal canceled before it was handed over.</summary>
    public IReadOnlyList<TEvent> CancelUnhanded { get; init; } = default!;

    /// <summary>What ends a goal in a given state when it can no longer go on (a drop, a stop).</summary>
    public Func<TState, IReadOnlyList<TEvent>> EndOnDrop { get; init; } = default!;
}

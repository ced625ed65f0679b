namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Collections.Generic;
using System.Runtime.CompilerServices;
using System.Threading;

/// <summary>
/// The state of one goal under a fixed transition table. A transition the table does not allow
/// is refused as a whole — the state stays as it was — and the caller logs it.
/// </summary>
/// <remarks>
/// No lock: one owner (a server's owner loop) makes every transition; readers on other threads
/// see the latest state published, a snapshot that may be one transition behind the owner.
/// </remarks>
internal sealed class GoalStateMachine<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    private readonly IReadOnlyDictionary<(TState From, TEvent Event), TState> table;

    // Replaced, never changed, on each transition, so a reader sees one whole state.
    private StrongBox<TState> state;

    public GoalStateMachine(IReadOnlyDictionary<(TState From, TEvent Event), TState> table, TState initial)
    {
        this.table = table;
        state = new StrongBox<TState>(initial);
    }

    public TState State => Volatile.Read(ref state).Value;

    /// <summary>Whether the table has an edge for <paramref name="trigger"/> from the current state.</summary>
    public bool Allows(TEvent trigger) => table.ContainsKey((State, trigger));

    /// <summary>Applies <paramref name="trigger"/> if the table allows it from the current state; only the owner calls it.</summary>
    public bool TryFire(TEvent trigger, out TState from, out TState to)
    {
        from = State;
        if (!table.TryGetValue((from, trigger), out to))
        {
            to = from;
            return false;
        }

        Volatile.Write(ref state, new StrongBox<TState>(to));
        return true;
    }
}

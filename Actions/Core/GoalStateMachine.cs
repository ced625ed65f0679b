namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Collections.Generic;

/// <summary>
/// The state of one goal under a fixed transition table. A transition the table does not allow
/// is refused as a whole — the state stays as it was — and the caller logs it.
/// </summary>
internal sealed class GoalStateMachine<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    private readonly IReadOnlyDictionary<(TState From, TEvent Event), TState> table;
    private readonly object gate = new();
    private TState state;

    public GoalStateMachine(IReadOnlyDictionary<(TState From, TEvent Event), TState> table, TState initial)
    {
        this.table = table;
        state = initial;
    }

    public TState State
    {
        get
        {
            lock (gate)
            {
                return state;
            }
        }
    }

    /// <summary>Applies <paramref name="trigger"/> if the table allows it from the current state.</summary>
    public bool TryFire(TEvent trigger, out TState from, out TState to)
    {
        lock (gate)
        {
            from = state;
            if (!table.TryGetValue((state, trigger), out to))
            {
                to = state;
                return false;
            }

            state = to;
            return true;
        }
    }
}

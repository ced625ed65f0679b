namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Threading;

/// <summary>
/// A goal handle's state and text as the engine last published them, read by any thread without a
/// lock: one immutable snapshot, replaced whole. A non-terminal state only ever moves forward
/// (<see cref="TryAdvance"/>), so a cancel marked by the caller and a status the engine decided
/// before it saw the cancel cannot undo one another.
/// </summary>
internal sealed class GoalStateCell<TState>
    where TState : struct, Enum
{
    private Snapshot current;

    public GoalStateCell(TState initial, string? text) => current = new Snapshot(initial, text);

    public TState State => Volatile.Read(ref current).State;

    public string? Text => Volatile.Read(ref current).Text;

    /// <summary>Moves to <paramref name="to"/> if <paramref name="canReach"/> allows it from the current state.</summary>
    public bool TryAdvance(TState to, string? text, Func<TState, TState, bool> canReach)
    {
        var next = new Snapshot(to, text);
        while (true)
        {
            Snapshot seen = Volatile.Read(ref current);
            if (!canReach(seen.State, to))
            {
                return false;
            }

            if (ReferenceEquals(Interlocked.CompareExchange(ref current, next, seen), seen))
            {
                return true;
            }
        }
    }

    /// <summary>Sets the end: nothing moves a goal on from it.</summary>
    public void End(TState state, string? text) => Volatile.Write(ref current, new Snapshot(state, text));

    private sealed record Snapshot(TState State, string? Text);
}

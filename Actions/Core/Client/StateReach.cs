namespace RosSharp.RosBridgeClient.Actions.Core;

using System.Collections.Generic;
using System.Linq;

/// <summary>
/// Which states a goal can reach from which, in one step or several, under a transition table.
/// Statuses travel on paths whose handlers may run out of order; a client uses this to tell an
/// older report (unreachable from what it knows) from a newer one.
/// </summary>
internal static class StateReach
{
    public static HashSet<(TState From, TState To)> Closure<TState, TEvent>(IReadOnlyDictionary<(TState From, TEvent Event), TState> table)
        where TState : struct
        where TEvent : struct
    {
        var pairs = new HashSet<(TState, TState)>(table.Select(edge => (edge.Key.From, edge.Value)));
        bool grew = true;
        while (grew)
        {
            grew = false;
            foreach ((TState a, TState b) in pairs.ToArray())
            {
                foreach ((TState c, TState d) in pairs.ToArray())
                {
                    if (EqualityComparer<TState>.Default.Equals(b, c) && pairs.Add((a, d)))
                    {
                        grew = true;
                    }
                }
            }
        }

        return pairs;
    }
}

namespace RosSharp.RosBridgeClient.Actions.Core;

using RosSharp.RosBridgeClient.Actions;

/// <summary>From a goal's state in the shared words to its outcome, for both dialects' mappings.</summary>
internal static class Outcomes
{
    /// <summary>The outcome of a terminal <paramref name="state"/>; <paramref name="notTerminal"/> for a state that is none (a result never carries one).</summary>
    public static GoalOutcome Of(GoalState state, GoalOutcome notTerminal) =>
        state >= GoalState.Succeeded ? (GoalOutcome)state : notTerminal;
}

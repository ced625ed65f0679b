namespace RosSharp.Samples.Fibonacci;

using System;
using RosSharp.RosBridgeClient.Actions;

/// <summary>How a Fibonacci goal ended, in the same words for both ROS generations.</summary>
/// <param name="Status">The terminal status as the dialect names it (<c>STATUS_SUCCEEDED</c>, <c>PREEMPTED</c>, …).</param>
/// <param name="Succeeded">Whether the goal succeeded.</param>
/// <param name="Canceled">Whether the goal ended because it was canceled (ROS 2 canceled; ROS 1 preempted or recalled).</param>
/// <param name="Sequence">The sequence the server returned, complete or partial.</param>
/// <param name="Error">Why the goal failed, when the bridge or server said.</param>
public sealed record FibonacciOutcome(string Status, bool Succeeded, bool Canceled, int[] Sequence, string? Error)
{
    /// <summary>The outcome of <paramref name="result"/>, whichever dialect it came through.</summary>
    /// <param name="result">How the goal ended.</param>
    /// <param name="sequence">The sequence a result message carries.</param>
    public static FibonacciOutcome From<TResult>(IGoalResult<TResult> result, Func<TResult, int[]> sequence)
        where TResult : class
    {
        ArgumentNullException.ThrowIfNull(result);
        ArgumentNullException.ThrowIfNull(sequence);
        return new FibonacciOutcome(
            result.DialectStatus.ToString(),
            result.Succeeded,
            result.Outcome == GoalOutcome.Canceled,
            result.Result is { } message ? sequence(message) : Array.Empty<int>(),
            result.Error);
    }
}

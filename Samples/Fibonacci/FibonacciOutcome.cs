namespace RosSharp.Samples.Fibonacci;

/// <summary>How a Fibonacci goal ended, in the same words for both ROS generations.</summary>
/// <param name="Status">The terminal status as the dialect names it (<c>STATUS_SUCCEEDED</c>, <c>PREEMPTED</c>, …).</param>
/// <param name="Succeeded">Whether the goal succeeded.</param>
/// <param name="Canceled">Whether the goal ended because it was canceled (ROS 2 canceled; ROS 1 preempted or recalled).</param>
/// <param name="Sequence">The sequence the server returned, complete or partial.</param>
/// <param name="Error">Why the goal failed, when the bridge or server said.</param>
public sealed record FibonacciOutcome(string Status, bool Succeeded, bool Canceled, int[] Sequence, string? Error);

namespace RosSharp.Tests.Support.Dialects;

/// <summary>How a goal of either generation ended, read off its <c>GoalResult</c>.</summary>
/// <param name="Status">The terminal status, as the dialect's <c>ActionStatus</c> names it.</param>
/// <param name="Succeeded">The result's own <c>Succeeded</c>.</param>
/// <param name="Sequence">The result's sequence, or null when there was no result.</param>
/// <param name="Error">The result's own <c>Error</c>.</param>
public sealed record FibonacciDialectResult(string Status, bool Succeeded, int[]? Sequence, string? Error);

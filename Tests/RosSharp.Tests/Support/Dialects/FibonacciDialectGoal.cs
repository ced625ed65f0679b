namespace RosSharp.Tests.Support.Dialects;

using System;
using System.Threading.Tasks;

/// <summary>
/// A goal handle of either ROS generation's async face, its status by the dialect's name for it.
/// The two faces have the same shape in different types, so the dialect hands in the handle's members.
/// </summary>
public sealed class FibonacciDialectGoal
{
    private readonly Func<string> status;
    private readonly Func<Task> cancel;
    private readonly Func<TimeSpan, Task<FibonacciDialectResult>> result;

    /// <summary>Wraps a handle: its id, and its status, cancel and result as the dialect reads them.</summary>
    public FibonacciDialectGoal(string goalId, Func<string> status, Func<Task> cancel, Func<TimeSpan, Task<FibonacciDialectResult>> result)
    {
        GoalId = goalId;
        this.status = status;
        this.cancel = cancel;
        this.result = result;
    }

    /// <summary>Wraps a handle whose results <paramref name="read"/> turns into a <see cref="FibonacciDialectResult"/>.</summary>
    public static FibonacciDialectGoal Of<TResult>(string goalId, Func<object> status, Func<Task> cancel, Func<TimeSpan, Task<TResult>> result, Func<TResult, FibonacciDialectResult> read) =>
        new(goalId, () => status().ToString()!, cancel, async timeout => read(await result(timeout)));

    /// <summary>The goal's id, as the client made it.</summary>
    public string GoalId { get; }

    /// <summary>The goal's status now, as the dialect's <c>ActionStatus</c> names it.</summary>
    public string Status => status();

    /// <summary>Asks the server to cancel the goal.</summary>
    public Task CancelAsync() => cancel();

    /// <summary>Waits up to <paramref name="timeout"/> for the goal's end.</summary>
    public Task<FibonacciDialectResult> GetResultAsync(TimeSpan timeout) => result(timeout);
}

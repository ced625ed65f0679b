namespace RosSharp.Samples.Fibonacci.Ros2;

extern alias ros2;

using System;
using System.Threading.Tasks;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

/// <summary>
/// The Fibonacci work for the async face, <see cref="ActionServer{TGoal, TFeedback, TResult}"/>:
/// one call per goal, so any number of goals run at once.
/// </summary>
/// <example>
/// <code>
/// var executor = new FibonacciExecutor(TimeSpan.Zero);
/// await using var server = new ActionServer&lt;FibonacciGoal, FibonacciFeedback, FibonacciResult&gt;(
///     socket, "/fibonacci", executor.ExecuteAsync, validate: FibonacciExecutor.Validate);
/// server.Start();
/// </code>
/// </example>
public sealed class FibonacciExecutor
{
    private readonly FibonacciWork<FibonacciGoal, FibonacciFeedback, FibonacciResult> work;

    /// <summary>An executor pausing <paramref name="step"/> between two terms.</summary>
    public FibonacciExecutor(TimeSpan step)
    {
        work = new FibonacciWork<FibonacciGoal, FibonacciFeedback, FibonacciResult>(Ros2Fibonacci.Messages, step);
    }

    /// <summary>Refuses orders below 1, with the reason; larger orders run until their next term would overflow.</summary>
    public static string? Validate(FibonacciGoal goal) => FibonacciSequence.Refusal(goal?.order ?? 0);

    /// <summary>
    /// Computes the sequence of the goal's order with feedback after each term; a cancel returns
    /// the partial sequence. A term that would overflow <c>int32</c> aborts the goal with the terms so far.
    /// </summary>
    public Task<FibonacciResult> ExecuteAsync(GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult> goal) => work.ExecuteAsync(goal);
}

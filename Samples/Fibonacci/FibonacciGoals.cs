namespace RosSharp.Samples.Fibonacci;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;

/// <summary>
/// The client side of the console programs, written once against
/// <see cref="IActionClient{TGoal, TFeedback, TResult}"/>: it serves a ROS 1 and a ROS 2 client
/// alike, and prints what ROS#'s Fibonacci client of each dialect prints.
/// </summary>
public static class FibonacciGoals
{
    /// <summary>
    /// Sends a goal of <paramref name="order"/> and writes its feedback and its end to
    /// <paramref name="output"/> as they arrive: <c>Feedback received: 0,1,1</c>, then
    /// <c>Result received: …</c>, <c>Status: …</c>, <c>Result (success?): …</c> and, when the goal
    /// failed with a reason, <c>Error: …</c>.
    /// </summary>
    /// <param name="client">Either dialect's client.</param>
    /// <param name="messages">The dialect's Fibonacci messages.</param>
    /// <param name="order">The order to ask for.</param>
    /// <param name="output">Where the lines go.</param>
    /// <param name="cancellationToken">Stops waiting for the connection.</param>
    /// <returns>The goal, to cancel it, and its outcome, which completes once its lines are written.</returns>
    public static async Task<(IGoalHandle<TFeedback, TResult> Goal, Task<FibonacciOutcome> Outcome)> SendAsync<TGoal, TFeedback, TResult>(
        IActionClient<TGoal, TFeedback, TResult> client,
        FibonacciMessages<TGoal, TFeedback, TResult> messages,
        int order,
        Action<string> output,
        CancellationToken cancellationToken = default)
        where TResult : class
    {
        ArgumentNullException.ThrowIfNull(client);
        ArgumentNullException.ThrowIfNull(messages);
        ArgumentNullException.ThrowIfNull(output);
        IGoalHandle<TFeedback, TResult> goal = await client.SendGoalAsync(messages.Goal(order), cancellationToken).ConfigureAwait(false);
        return (goal, ReportAsync(goal, messages, output));
    }

    private static async Task<FibonacciOutcome> ReportAsync<TGoal, TFeedback, TResult>(
        IGoalHandle<TFeedback, TResult> goal,
        FibonacciMessages<TGoal, TFeedback, TResult> messages,
        Action<string> output)
        where TResult : class
    {
        // The feedback stream ends with the goal, so every feedback line comes before the end's.
        await foreach (TFeedback feedback in goal.ReadFeedbackAsync().ConfigureAwait(false))
        {
            output("Feedback received: " + string.Join(messages.Separator, messages.FeedbackSequence(feedback)));
        }

        IGoalResult<TResult> result = await goal.Result.ConfigureAwait(false);
        if (result.Result is not null || messages.ReportsEveryEnd)
        {
            output("Result received: " + string.Join(messages.Separator, result.Result is { } message ? messages.ResultSequence(message) : Array.Empty<int>()));
            output("Status: " + result.DialectStatus);
            output("Result (success?): " + result.Succeeded);
            if (result.Error is not null)
            {
                output("Error: " + result.Error);
            }

            if (messages.ShowsGoalId)
            {
                output("Frame ID: " + goal.GoalId);
            }
        }

        return FibonacciOutcome.From(result, messages.ResultSequence);
    }
}

namespace RosSharp.Samples.Fibonacci;

using System;
using System.Collections.Generic;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;

/// <summary>
/// The Fibonacci work of one goal, written once against
/// <see cref="IGoalContext{TGoal, TFeedback, TResult}"/>: the execute delegate of a ROS 1 and a
/// ROS 2 async <c>ActionServer</c> alike. One call per goal, so any number of goals can run at once.
/// </summary>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class FibonacciWork<TGoal, TFeedback, TResult>
    where TResult : class
{
    private readonly FibonacciMessages<TGoal, TFeedback, TResult> messages;
    private readonly TimeSpan step;
    private readonly Log log;

    /// <summary>Work pausing <paramref name="step"/> between two terms, telling <paramref name="log"/> how each goal goes.</summary>
    public FibonacciWork(FibonacciMessages<TGoal, TFeedback, TResult> messages, TimeSpan step, Log? log = null)
    {
        this.messages = messages ?? throw new ArgumentNullException(nameof(messages));
        this.step = step;
        this.log = log ?? (_ => { });
    }

    /// <summary>Refuses orders below 1, with the reason; larger orders run until their next term would overflow.</summary>
    public string? Validate(TGoal goal) => FibonacciSequence.Refusal(goal is null ? 0 : messages.Order(goal));

    /// <summary>
    /// Computes the sequence of the goal's order with feedback after each term; a cancel returns
    /// the partial sequence (the server then ends the goal canceled with it). A term that would
    /// overflow <c>int32</c> aborts the goal with the terms so far.
    /// </summary>
    public async Task<TResult> ExecuteAsync(IGoalContext<TGoal, TFeedback, TResult> goal)
    {
        ArgumentNullException.ThrowIfNull(goal);
        log("Fibonacci Action Server: Accepted, executing.");
        List<int> sequence = FibonacciSequence.Start();
        goal.PublishFeedback(messages.Feedback(sequence.ToArray()));
        for (int i = 1; i < messages.Order(goal.Goal) && !goal.CancellationToken.IsCancellationRequested; i++)
        {
            if (step > TimeSpan.Zero)
            {
                try
                {
                    await Task.Delay(step, goal.CancellationToken).ConfigureAwait(false);
                }
                catch (OperationCanceledException)
                {
                    break;
                }
            }

            if (!FibonacciSequence.TryAddNext(sequence))
            {
                // Orders above 46 run until here, so a cancel sent meanwhile still cancels them.
                TResult partial = messages.Result(sequence.ToArray());
                log("Fibonacci Action Server: " + FibonacciSequence.OrderTooLarge);
                await goal.SetAbortedAsync(partial, FibonacciSequence.OrderTooLarge).ConfigureAwait(false);
                return partial;
            }

            goal.PublishFeedback(messages.Feedback(sequence.ToArray()));
            log("Fibonacci Action Server: Publishing feedback: " + string.Join(messages.Separator, sequence));
        }

        log(goal.IsCancelRequested ? "Fibonacci Action Server: Canceled." : "Final result: " + string.Join(messages.Separator, sequence));
        return messages.Result(sequence.ToArray());
    }
}

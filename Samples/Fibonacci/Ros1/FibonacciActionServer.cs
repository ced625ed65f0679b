namespace RosSharp.Samples.Fibonacci.Ros1;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// The ROS 1 Fibonacci server of the reference, with its defects fixed: each goal has its own
/// cancellation, made before the worker starts, and the result always carries its status and id.
/// </summary>
public class FibonacciActionServer : ActionServer<FibonacciAction, FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
{
    private CancellationTokenSource goalCanceled = new();

    /// <summary>A server of <paramref name="actionName"/> that logs through <paramref name="log"/>.</summary>
    public FibonacciActionServer(string actionName, RosSocket rosSocket, Log log)
    {
        this.actionName = actionName;
        this.rosSocket = rosSocket;
        this.log = log;
        action = new FibonacciAction();
    }

    /// <summary>The pause between two terms; the reference's 1 s unless set (zero is allowed).</summary>
    public TimeSpan StepDelay { get; set; } = TimeSpan.FromSeconds(1);

    /// <summary>The feedback sequence so far, <c>0,1,1,2</c>.</summary>
    public string GetFeedbackSequenceString() => action != null ? string.Join(",", action.action_feedback.feedback.sequence) : "";

    /// <summary>The result sequence, <c>0,1,1,2,3</c>.</summary>
    public string GetResultSequenceString() => action != null ? string.Join(",", action.action_result.result.sequence) : "";

    /// <summary>Whether the current goal's order is accepted: 1 and above (above <see cref="FibonacciSequence.MaxOrder"/> it is aborted when its next term would overflow).</summary>
    protected bool IsGoalValid() => FibonacciSequence.Refusal(action.action_goal.goal.order) is null;

    /// <inheritdoc />
    protected override void OnGoalReceived()
    {
        string? refusal = FibonacciSequence.Refusal(action.action_goal.goal.order);
        if (refusal is null)
        {
            SetAccepted("Fibonacci Action Server: The goal has been accepted");
        }
        else
        {
            SetRejected("Fibonacci Action Server: " + refusal);
        }
    }

    /// <inheritdoc />
    protected override void OnGoalRecalling(GoalID goalID) => log("Fibonacci Action Server: Recalling goal " + goalID?.id);

    /// <inheritdoc />
    protected override void OnGoalRejected() => log("Fibonacci Action Server: " + FibonacciSequence.Refusal(action.action_goal.goal.order) + " Goal Rejected");

    /// <inheritdoc />
    protected override void OnGoalActive()
    {
        log("Fibonacci Action Server: Accepted, executing.");
        // A fresh token per goal, made before the worker starts: a cancel can never slip past it.
        goalCanceled = new CancellationTokenSource();
        CancellationToken token = goalCanceled.Token;
        int order = action.action_goal.goal.order;
        _ = Task.Run(() => ExecuteFibonacciGoal(order, token));
    }

    /// <inheritdoc />
    protected override void OnGoalPreempting()
    {
        log("Fibonacci Action Server: Preempting.");
        goalCanceled.Cancel();
    }

    /// <inheritdoc />
    protected override void OnGoalSucceeded() => log("Fibonacci Action Server: Succeeded.");

    /// <inheritdoc />
    protected override void OnGoalAborted() => log("Fibonacci Action Server: Aborted.");

    /// <inheritdoc />
    protected override void OnGoalCanceled() => log("Fibonacci Action Server: Canceled.");

    /// <summary>Computes the sequence term by term, with feedback after each, until done or preempted.</summary>
    private async Task ExecuteFibonacciGoal(int order, CancellationToken canceled)
    {
        List<int> sequence = FibonacciSequence.Start();
        try
        {
            action.action_feedback.feedback.sequence = sequence.ToArray();
            PublishFeedback();
            for (int i = 1; i < order; i++)
            {
                await Task.Delay(StepDelay, canceled).ConfigureAwait(false);
                if (!FibonacciSequence.TryAddNext(sequence))
                {
                    // Orders above 46 run until here, so a cancel sent meanwhile still preempts them.
                    SetAborted(new FibonacciResult { sequence = sequence.ToArray() }, "Fibonacci Action Server: " + FibonacciSequence.OrderTooLarge);
                    return;
                }

                action.action_feedback.feedback.sequence = sequence.ToArray();
                PublishFeedback();
                log("Fibonacci Action Server: Publishing feedback: " + GetFeedbackSequenceString());
            }

            SetSucceeded(new FibonacciResult { sequence = sequence.ToArray() });
            log("Final result: " + GetResultSequenceString());
        }
        catch (OperationCanceledException)
        {
            SetCanceled(new FibonacciResult { sequence = sequence.ToArray() });
        }
    }
}

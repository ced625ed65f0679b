namespace RosSharp.Samples.Fibonacci.Ros2;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using ros2::RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// The ROS 2 Fibonacci server of the reference, with its defects fixed: each goal has its own
/// cancellation, set before the worker starts, so no cancel is lost; the worker never blocks a hook.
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

    /// <summary>The pause between two terms; the reference's 0.5 s unless set (zero is allowed).</summary>
    public TimeSpan StepDelay { get; set; } = TimeSpan.FromMilliseconds(500);

    /// <summary>The feedback sequence so far, <c>0, 1, 1, 2</c>.</summary>
    public string GetFeedbackSequenceString() => action != null ? string.Join(", ", action.action_feedback.values.partial_sequence) : "";

    /// <summary>The result sequence, <c>0, 1, 1, 2, 3</c>.</summary>
    public string GetResultSequenceString() => action != null ? string.Join(", ", action.action_result.values.sequence) : "";

    /// <summary>Whether the current goal's order is accepted: 1 and above (above <see cref="FibonacciSequence.MaxOrder"/> it is aborted when its next term would overflow).</summary>
    protected bool IsGoalValid() => FibonacciSequence.Refusal(action.action_goal.args.order) is null;

    /// <inheritdoc />
    protected override void OnGoalReceived()
    {
        string? refusal = FibonacciSequence.Refusal(action.action_goal.args.order);
        if (refusal is null)
        {
            SetExecuting();
        }
        else
        {
            // Logged first: once SetAborted has run, the result may already be on its way to the
            // client, and a reader of both should see the reason before the answer.
            log("Fibonacci Action Server: " + refusal);
            SetAborted(refusal);
        }
    }

    /// <inheritdoc />
    protected override void OnGoalExecuting()
    {
        log("Fibonacci Action Server: Accepted, executing.");
        // A fresh token per goal, made before the worker starts: a cancel can never slip past it.
        goalCanceled = new CancellationTokenSource();
        CancellationToken token = goalCanceled.Token;
        string goalId = CurrentGoalId!;
        int order = action.action_goal.args.order;
        _ = Task.Run(() => ExecuteFibonacciGoal(goalId, order, token));
    }

    /// <inheritdoc />
    protected override void OnGoalCanceling()
    {
        log("Fibonacci Action Server: Cancelling.");
        goalCanceled.Cancel();
    }

    /// <inheritdoc />
    protected override void OnGoalSucceeded() => log("Fibonacci Action Server: Succeeded.");

    /// <inheritdoc />
    protected override void OnGoalAborted() => log("Fibonacci Action Server: Aborted.");

    /// <inheritdoc />
    protected override void OnGoalCanceled() => log("Fibonacci Action Server: Canceled.");

    /// <summary>
    /// Computes the sequence term by term, with feedback after each, until done or canceled. A
    /// goal can also end without this worker (aborted when the connection drops): then the server
    /// has moved on, perhaps to the next goal, and this worker stops without touching it.
    /// </summary>
    private async Task ExecuteFibonacciGoal(string goalId, int order, CancellationToken canceled)
    {
        bool StillMine() => CurrentGoalId == goalId;
        try
        {
            List<int> sequence = FibonacciSequence.Start();
            action.action_feedback.values.partial_sequence = sequence.ToArray();
            PublishFeedback();
            for (int i = 1; i < order; i++)
            {
                await Task.Delay(StepDelay, canceled).ConfigureAwait(false);
                if (!StillMine())
                {
                    return;
                }

                if (!FibonacciSequence.TryAddNext(sequence))
                {
                    // Orders above 46 run until here, so a cancel sent meanwhile still cancels them.
                    action.action_result.values.sequence = sequence.ToArray();
                    log("Fibonacci Action Server: " + FibonacciSequence.OrderTooLarge);
                    SetAborted(FibonacciSequence.OrderTooLarge);
                    return;
                }

                action.action_feedback.values.partial_sequence = sequence.ToArray();
                PublishFeedback();
                log("Fibonacci Action Server: Publishing feedback: " + GetFeedbackSequenceString());
            }

            if (StillMine())
            {
                action.action_result.values.sequence = sequence.ToArray();
                SetSucceeded();
                log("Final result: " + GetResultSequenceString());
            }
        }
        catch (OperationCanceledException) when (StillMine())
        {
            action.action_result.values.sequence = action.action_feedback.values.partial_sequence;
            if (GetStatus() != ActionStatus.STATUS_ABORTED)
            {
                SetCanceled();
            }
        }
        catch (OperationCanceledException)
        {
            // Canceled after its goal had already ended otherwise: nothing is left to end.
        }
    }
}

namespace RosSharp.Samples.Fibonacci.Ros2;

extern alias ros2;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using ros2::RosSharp.RosBridgeClient.Actionlib;

/// <summary>The ROS 2 Fibonacci client of the reference, printing feedback and the result as they arrive.</summary>
public class FibonacciActionClient : ActionClient<FibonacciAction, FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
{
    private readonly Action<string> output;

    /// <summary>A client of <paramref name="actionName"/> that prints to the console.</summary>
    public FibonacciActionClient(string actionName, RosSocket rosSocket)
        : this(actionName, rosSocket, Console.WriteLine)
    {
    }

    /// <summary>A client of <paramref name="actionName"/> that writes its lines to <paramref name="output"/>.</summary>
    public FibonacciActionClient(string actionName, RosSocket rosSocket, Action<string> output)
    {
        this.actionName = actionName;
        this.rosSocket = rosSocket;
        this.output = output ?? throw new ArgumentNullException(nameof(output));
        action = new FibonacciAction();
        goalStatus = new GoalStatus();
    }

    /// <inheritdoc />
    public override void SetActionGoal(FibonacciGoal fibonacciOrder, bool feedback = true, int fragmentSize = int.MaxValue, string compression = "none")
    {
        action.action_goal.action = actionName;
        action.action_goal.args = fibonacciOrder;
        action.action_goal.feedback = feedback;
        action.action_goal.fragment_size = fragmentSize;
        action.action_goal.compression = compression;
    }

    /// <inheritdoc />
    public override FibonacciActionGoal GetActionGoal() => action.action_goal;

    /// <summary>Completes when the goal sent last has ended, in the words both dialects share.</summary>
    public Task<FibonacciOutcome> Outcome => (Result ?? throw new InvalidOperationException("No goal was sent.")).ContinueWith(
        t => FibonacciOutcome.From(t.Result, r => r.sequence ?? Array.Empty<int>()),
        CancellationToken.None,
        TaskContinuationOptions.ExecuteSynchronously,
        TaskScheduler.Default);

    /// <summary>Sends a goal of <paramref name="order"/>; its end is <see cref="Outcome"/>.</summary>
    public void SendGoal(int order)
    {
        SetActionGoal(new FibonacciGoal { order = order });
        SendGoal();
    }

    /// <summary>The status of the latest goal in words (<c>STATUS_SUCCEEDED</c>, …).</summary>
    public string GetStatusString() => goalStatus != null ? ((ActionStatus)goalStatus.status).ToString() : "";

    /// <summary>The latest feedback, <c>0, 1, 1, 2</c>.</summary>
    public string GetFeedbackString() => action != null ? string.Join(", ", action.action_feedback.values.partial_sequence) : "";

    /// <summary>The result, <c>0, 1, 1, 2, 3</c>.</summary>
    public string GetResultString() => action != null ? string.Join(", ", action.action_result.values.sequence) : "";

    /// <inheritdoc />
    protected override void OnStatusUpdated()
    {
        // The console shows the status with the result.
    }

    /// <inheritdoc />
    protected override void OnFeedbackReceived() => output("Feedback received: " + GetFeedbackString());

    /// <inheritdoc />
    protected override void OnResultReceived()
    {
        output("Result received: " + GetResultString());
        output("Status: " + GetStatusString());
        output("Result (success?): " + lastResultSuccess);
        if (lastResultError is not null)
        {
            output("Error: " + lastResultError);
        }

        output("Frame ID: " + action.action_result.id);
    }
}

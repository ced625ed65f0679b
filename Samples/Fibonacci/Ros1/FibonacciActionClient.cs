namespace RosSharp.Samples.Fibonacci.Ros1;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>The ROS 1 Fibonacci client of the reference; it also prints feedback and the result as they arrive.</summary>
public class FibonacciActionClient : ActionClient<FibonacciAction, FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
{
    /// <summary>The order <see cref="GetActionGoal"/> puts into the goal.</summary>
    public int fibonacciOrder;

    /// <summary>The latest status, as text.</summary>
    public string status = "";

    /// <summary>The latest feedback, as text.</summary>
    public string feedback = "";

    /// <summary>The result, as text.</summary>
    public string result = "";

    private readonly Action<string> output;

    /// <summary>A client of <paramref name="actionName"/> that prints nothing, as the reference's.</summary>
    public FibonacciActionClient(string actionName, RosSocket rosSocket)
        : this(actionName, rosSocket, _ => { })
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

    /// <summary>Completes when the goal sent last has ended, in the words both dialects share.</summary>
    public Task<FibonacciOutcome> Outcome => (Result ?? throw new InvalidOperationException("No goal was sent.")).ContinueWith(
        t => FibonacciOutcome.From(t.Result, r => r.sequence ?? Array.Empty<int>()),
        CancellationToken.None,
        TaskContinuationOptions.ExecuteSynchronously,
        TaskScheduler.Default);

    /// <summary>Sends a goal of <paramref name="order"/>; its end is <see cref="Outcome"/>.</summary>
    public void SendGoal(int order)
    {
        fibonacciOrder = order;
        SendGoal();
    }

    /// <summary>The status of the latest goal in words (<c>SUCCEEDED</c>, …).</summary>
    public string GetStatusString() => goalStatus != null ? ((ActionStatus)goalStatus.status).ToString() : "";

    /// <summary>The latest feedback, <c>0,1,1,2</c>.</summary>
    public string GetFeedbackString() => action != null ? string.Join(",", action.action_feedback.feedback.sequence) : "";

    /// <summary>The result, <c>0,1,1,2,3</c>.</summary>
    public string GetResultString() => action != null ? string.Join(",", action.action_result.result.sequence) : "";

    /// <inheritdoc />
    protected override FibonacciActionGoal GetActionGoal()
    {
        action.action_goal.goal.order = fibonacciOrder;
        return action.action_goal;
    }

    /// <inheritdoc />
    protected override void OnStatusUpdated() => status = GetStatusString();

    /// <inheritdoc />
    protected override void OnFeedbackReceived()
    {
        feedback = GetFeedbackString();
        output("Feedback received: " + feedback);
    }

    /// <inheritdoc />
    protected override void OnResultReceived()
    {
        result = GetResultString();
        status = GetStatusString();
        output("Result received: " + result);
        output("Status: " + status);
        output("Result (success?): " + lastResultSuccess);
        if (!lastResultSuccess && goalStatus.text.Length > 0)
        {
            output("Error: " + goalStatus.text);
        }
    }
}

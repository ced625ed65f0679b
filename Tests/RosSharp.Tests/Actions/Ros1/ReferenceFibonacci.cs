namespace RosSharp.Tests.Actions.Ros1;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Threading;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// A Fibonacci server on the reference API, shaped like ROS#'s but driven by the test: the worker
/// publishes feedback and then waits for <see cref="Step"/> (or for the preemption), so every
/// message is expected before the next is sent. It records the hooks it sees.
/// </summary>
internal sealed class SteppedFibonacciServer : ActionServer<FibonacciAction, FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
{
    /// <summary>An order that makes the worker abort.</summary>
    public const int AbortingOrder = 99;

    /// <summary>An order that makes the worker set statuses directly.</summary>
    public const int DirectStatusOrder = 77;

    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);
    private readonly AutoResetEvent step = new(false);
    private readonly ManualResetEvent stop = new(false);
    private Thread? worker;

    public SteppedFibonacciServer(string actionName, RosSocket rosSocket)
    {
        this.actionName = actionName;
        this.rosSocket = rosSocket;
        log = Lines.Enqueue;
        action = new FibonacciAction();
        timeStep = 0.1f;
    }

    public ConcurrentQueue<string> Hooks { get; } = new();

    public ConcurrentQueue<string> Lines { get; } = new();

    /// <summary>Whether preempting stops and joins the worker (as ROS#'s does) or leaves it to <see cref="StopWorker"/>.</summary>
    public bool JoinOnPreempt { get; set; } = true;

    public void Step() => step.Set();

    public void StopWorker() => stop.Set();

    protected override void OnGoalReceived()
    {
        Hooks.Enqueue("Received " + action.action_goal.goal.order);
        if (action.action_goal.goal.order >= 1)
        {
            SetAccepted("accepted");
        }
        else
        {
            SetRejected("the order must be at least 1");
        }
    }

    protected override void OnGoalRecalling(GoalID goalID) => Hooks.Enqueue("Recalling " + goalID.id);

    protected override void OnGoalRejected() => Hooks.Enqueue("Rejected");

    protected override void OnGoalActive()
    {
        Hooks.Enqueue("Active");
        stop.Reset();
        worker = new Thread(Execute);
        worker.Start();
    }

    protected override void OnGoalPreempting()
    {
        Hooks.Enqueue("Preempting");
        if (JoinOnPreempt)
        {
            stop.Set();
            worker?.Join();
        }
    }

    protected override void OnGoalSucceeded()
    {
        Hooks.Enqueue("Succeeded");
        UpdateAndPublishStatus(ActionStatus.SUCCEEDED);
    }

    protected override void OnGoalAborted()
    {
        // Left empty, as ROS#'s is: the goal must end at the client all the same.
    }

    protected override void OnGoalCanceled()
    {
        Hooks.Enqueue("Canceled");
        PublishResult();
    }

    private void Execute()
    {
        int order = action.action_goal.goal.order;
        if (order == AbortingOrder)
        {
            action.action_result.result.sequence = new[] { 0 };
            SetAborted(null, "the order is too large");
            return;
        }

        if (order == DirectStatusOrder)
        {
            UpdateAndPublishStatus(ActionStatus.PENDING);
            UpdateAndPublishStatus(ActionStatus.SUCCEEDED);
            return;
        }

        var sequence = new List<int> { 0, 1 };
        for (int i = 1; i < order; i++)
        {
            action.action_feedback.feedback.sequence = sequence.ToArray();
            PublishFeedback();
            if (WaitHandle.WaitAny(new WaitHandle[] { step, stop }, Bound) != 0)
            {
                action.action_result.result.sequence = sequence.ToArray();
                SetCanceled();
                return;
            }

            sequence.Add(sequence[i] + sequence[i - 1]);
        }

        action.action_result.result.sequence = sequence.ToArray();
        SetSucceeded();
    }
}

/// <summary>A Fibonacci client on the reference API that records what its hooks see, at the moment they see it.</summary>
internal sealed class RecordingFibonacciClient : ActionClient<FibonacciAction, FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
{
    public RecordingFibonacciClient(string actionName, RosSocket rosSocket)
    {
        this.actionName = actionName;
        this.rosSocket = rosSocket;
        action = new FibonacciAction();
    }

    public int fibonacciOrder;

    public ConcurrentQueue<string> Events { get; } = new();

    public ConcurrentQueue<int[]> FeedbackSeen { get; } = new();

    public FibonacciAction Action => action;

    protected override FibonacciActionGoal GetActionGoal()
    {
        action.action_goal.goal.order = fibonacciOrder;
        return action.action_goal;
    }

    protected override void OnStatusUpdated() =>
        Events.Enqueue($"status {goalStatus.goal_id.id} {(ActionStatus)goalStatus.status}");

    protected override void OnFeedbackReceived()
    {
        FeedbackSeen.Enqueue(action.action_feedback.feedback.sequence);
        Events.Enqueue($"feedback {action.action_feedback.status.goal_id.id}");
    }

    protected override void OnResultReceived() =>
        Events.Enqueue($"result {goalStatus.goal_id.id} {(ActionStatus)goalStatus.status} {lastResultSuccess} {string.Join(",", action.action_result.result.sequence)}");
}

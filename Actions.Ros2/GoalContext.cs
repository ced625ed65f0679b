namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// One goal on a ROS 2 <see cref="ActionServer{TGoal, TFeedback, TResult}"/>: the goal, a token
/// that fires when the client cancels, feedback, and the transitions of the <c>action_msgs</c>
/// state machine. A transition the state machine does not allow is refused (it returns
/// <c>false</c> and is logged) and changes nothing. The result is published at the terminal
/// transition, exactly once.
/// </summary>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class GoalContext<TGoal, TFeedback, TResult>
    where TGoal : Message
    where TFeedback : Message
    where TResult : Message, new()
{
    private readonly RosSocket socket;
    private readonly GoalStateMachine<ActionStatus, GoalEvent> machine = new(GoalTransitions.Table, ActionStatus.STATUS_UNKNOWN);
    private readonly CancellationTokenSource canceled = new();
    private readonly TaskCompletionSource<ActionStatus> completion = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private readonly Action<GoalContext<TGoal, TFeedback, TResult>>? onCancelRequested;
    private int cancelPending;

    internal GoalContext(RosSocket socket, string actionName, string goalId, TGoal goal, Action<GoalContext<TGoal, TFeedback, TResult>>? onCancelRequested)
    {
        this.socket = socket;
        ActionName = actionName;
        GoalId = goalId;
        Goal = goal;
        this.onCancelRequested = onCancelRequested;
    }

    /// <summary>The action's name.</summary>
    public string ActionName { get; }

    /// <summary>The goal's id (the bridge's, <c>action_goal:&lt;action&gt;:&lt;n&gt;</c>).</summary>
    public string GoalId { get; }

    /// <summary>The goal.</summary>
    public TGoal Goal { get; }

    /// <summary>Where the goal stands; <see cref="ActionStatus.STATUS_UNKNOWN"/> until it is accepted or rejected.</summary>
    public ActionStatus Status => machine.State;

    /// <summary>Fires when the client asks to cancel the goal, or the server stops.</summary>
    public CancellationToken CancellationToken => canceled.Token;

    /// <summary>Whether a cancel has been asked for.</summary>
    public bool IsCancelRequested => canceled.IsCancellationRequested || Volatile.Read(ref cancelPending) == 1;

    /// <summary>Completes with the terminal status once the goal has ended and its result was sent.</summary>
    public Task<ActionStatus> Completion => completion.Task;

    /// <summary>
    /// Accepts the goal and starts executing it (unknown → accepted → executing). A cancel that
    /// arrived before this is applied right after, so it is never lost.
    /// </summary>
    public bool SetExecuting()
    {
        if (!Fire(GoalEvent.Accept) && Status != ActionStatus.STATUS_ACCEPTED)
        {
            return false;
        }

        if (!Fire(GoalEvent.Execute))
        {
            return false;
        }

        if (Interlocked.Exchange(ref cancelPending, 0) == 1)
        {
            RequestCancel();
        }

        return true;
    }

    /// <summary>
    /// Refuses the goal before it is accepted. Through rosbridge that is aborting it: the ROS 2
    /// goal was accepted before the bridge passed it on, so the client sees it aborted (status 6,
    /// no result). <paramref name="reason"/> goes to the log; rosbridge has no field that carries it.
    /// </summary>
    public bool SetRejected(string reason)
    {
        if (!Fire(GoalEvent.Reject))
        {
            return false;
        }

        socket.LogSink.Info($"Goal {GoalId} of {ActionName} refused: {reason ?? "no reason given"}");
        // As roslibjs's setFailed: result false and no values, which rosbridge turns into an abort.
        Finish(ActionStatus.STATUS_ABORTED, null, succeeded: false);
        return true;
    }

    /// <summary>Sends feedback; refused (and logged) unless the goal is executing or canceling.</summary>
    public bool PublishFeedback(TFeedback feedback)
    {
        ActionStatus status = Status;
        if (status is not (ActionStatus.STATUS_EXECUTING or ActionStatus.STATUS_CANCELING))
        {
            socket.LogSink.Warn($"Feedback for goal {GoalId} of {ActionName} refused: the goal is {status}.");
            return false;
        }

        socket.SendActionFeedback(ActionName, GoalId, feedback);
        return true;
    }

    /// <summary>Ends the goal as succeeded with <paramref name="result"/>.</summary>
    public bool SetSucceeded(TResult result) =>
        Fire(GoalEvent.Succeed) && Finish(ActionStatus.STATUS_SUCCEEDED, result ?? new TResult(), succeeded: true);

    /// <summary>
    /// Ends the goal as aborted (status 6). <paramref name="result"/>, a partial result, reaches
    /// the client if given; <paramref name="reason"/> goes to the log, since rosbridge carries no
    /// error text from an advertiser.
    /// </summary>
    public bool SetAborted(TResult? result = null, string? reason = null)
    {
        if (!Fire(GoalEvent.Abort))
        {
            return false;
        }

        if (reason is not null)
        {
            socket.LogSink.Info($"Goal {GoalId} of {ActionName} aborted: {reason}");
        }

        // rosbridge (action_result.py) aborts a goal answered result:false and drops its values; a
        // partial result travels only as result:true with status 6, which it also ends aborted.
        return result is null
            ? Finish(ActionStatus.STATUS_ABORTED, null, succeeded: false)
            : Finish(ActionStatus.STATUS_ABORTED, result, succeeded: true);
    }

    /// <summary>Ends a canceling goal as canceled; <paramref name="result"/> (a partial result, if any) goes to the client.</summary>
    public bool SetCanceled(TResult? result = null) =>
        Fire(GoalEvent.Canceled) && Finish(ActionStatus.STATUS_CANCELED, result ?? new TResult(), succeeded: true);

    /// <summary>A client's cancel: executing or accepted goals move to canceling; one not yet accepted keeps it for later.</summary>
    internal void RequestCancel()
    {
        if (Status == ActionStatus.STATUS_UNKNOWN)
        {
            Volatile.Write(ref cancelPending, 1);
            return;
        }

        if (!Fire(GoalEvent.CancelRequest))
        {
            return;
        }

        // Not on the caller's thread: token callbacks are user code that may block.
        ThreadPool.QueueUserWorkItem(static s => ((CancellationTokenSource)s!).Cancel(), canceled);
        onCancelRequested?.Invoke(this);
    }

    /// <summary>Ends, as canceled, a goal whose cancel came before anyone started it.</summary>
    internal bool CancelBeforeStart() =>
        Fire(GoalEvent.Accept) && Fire(GoalEvent.CancelRequest) && SetCanceled();

    /// <summary>Ends a goal that can no longer go on (server stopping, connection lost) in the nearest legal way.</summary>
    internal void End(string reason)
    {
        Volatile.Write(ref cancelPending, 1);
        EndInState(reason);

        // Only now, with the goal ended, does the handler's token fire: a handler that returns on
        // it can no longer race the end we chose here.
        ThreadPool.QueueUserWorkItem(static s => ((CancellationTokenSource)s!).Cancel(), canceled);
    }

    private void EndInState(string reason)
    {
        switch (Status)
        {
            case ActionStatus.STATUS_UNKNOWN:
                SetRejected(reason);
                break;
            case ActionStatus.STATUS_ACCEPTED:
                // Accepted but not executing: the only way out is through canceling.
                if (Fire(GoalEvent.CancelRequest))
                {
                    SetCanceled();
                }

                break;
            case ActionStatus.STATUS_EXECUTING or ActionStatus.STATUS_CANCELING:
                SetAborted(null, reason);
                break;
        }
    }

    private bool Fire(GoalEvent trigger)
    {
        if (machine.TryFire(trigger, out ActionStatus from, out _))
        {
            return true;
        }

        socket.LogSink.Warn($"Goal {GoalId} of {ActionName}: {trigger} refused in state {from}.");
        return false;
    }

    private bool Finish(ActionStatus status, object? values, bool succeeded)
    {
        try
        {
            socket.SendActionResult(ActionName, GoalId, values, (int)status, succeeded);
        }
        catch (RosConnectionException e)
        {
            socket.LogSink.Warn($"The result of goal {GoalId} of {ActionName} could not be sent: {e.Message}");
        }

        completion.TrySetResult(status);
        return true;
    }
}

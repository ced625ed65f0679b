namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.Std;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// One goal on an actionlib <see cref="ActionServer{TGoal, TFeedback, TResult}"/>: the goal, a
/// token that fires when it is to be canceled, feedback, and the transitions of actionlib's goal
/// state machine. A transition the state machine does not allow is refused (it returns
/// <c>false</c> and is logged) and changes nothing. The result, with the terminal status and the
/// goal's id, is published at the terminal transition, exactly once.
/// </summary>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class GoalContext<TGoal, TFeedback, TResult>
    where TGoal : Message, new()
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    private readonly ActionServer<TGoal, TFeedback, TResult> server;
    private readonly GoalStateMachine<ActionStatus, GoalEvent> machine = new(GoalTransitions.Table, ActionStatus.PENDING);

    // Serializes each transition with what it publishes, so no feedback follows the result and
    // a decision ("cancel requested yet?") cannot be overtaken between reading and acting.
    private readonly object gate = new();
    private readonly CancellationTokenSource canceled = new();
    private readonly TaskCompletionSource<ActionStatus> completion = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private string text = "";
    private int cancelRequested;

    internal GoalContext(ActionServer<TGoal, TFeedback, TResult> server, string id, Time stamp, TGoal goal)
    {
        this.server = server;
        Id = id;
        Stamp = stamp;
        Goal = goal;
    }

    /// <summary>The action's name.</summary>
    public string ActionName => server.ActionName;

    /// <summary>The goal's identity: the client's id and stamp, or the server's where the client left them empty.</summary>
    public GoalID GoalId => new() { id = Id, stamp = RosTime.Copy(Stamp) };

    /// <summary>The goal.</summary>
    public TGoal Goal { get; }

    /// <summary>Where the goal stands; <see cref="ActionStatus.PENDING"/> until it is accepted or rejected.</summary>
    public ActionStatus Status => machine.State;

    /// <summary>The text of the last transition, as the status array carries it.</summary>
    public string StatusText
    {
        get
        {
            lock (gate)
            {
                return text;
            }
        }
    }

    /// <summary>Fires when a client asks to cancel the goal, a newer goal preempts it, the server stops, or its connection to rosbridge is lost.</summary>
    public CancellationToken CancellationToken => canceled.Token;

    /// <summary>Whether a cancel has been asked for (the goal is, or was, preempting or recalling).</summary>
    public bool IsCancelRequested => Volatile.Read(ref cancelRequested) == 1;

    /// <summary>Completes with the terminal status once the goal has ended and its result was published.</summary>
    public Task<ActionStatus> Completion => completion.Task;

    internal string Id { get; }

    internal Time Stamp { get; }

    /// <summary>Publishes feedback with the goal's id and current status; refused (and logged) unless the goal is active or preempting.</summary>
    public bool PublishFeedback(TFeedback feedback)
    {
        if (feedback is null)
        {
            throw new ArgumentNullException(nameof(feedback));
        }

        ActionStatus status;
        // In the server's publication order, so no status array read before it is published after it.
        lock (server.PublicationGate)
        lock (gate)
        {
            status = machine.State;
            if (status is ActionStatus.ACTIVE or ActionStatus.PREEMPTING)
            {
                server.PublishFeedback(StatusOf(status), feedback);
                return true;
            }
        }

        // Logged outside the gate: the log may be the user's delegate.
        server.Log.Warn($"Feedback for goal {Id} of {ActionName} refused: the goal is {status}.");
        return false;
    }

    /// <summary>Takes the goal on: pending → active, or recalling → preempting (the cancel stands).</summary>
    public bool SetAccepted(string text = "") => Fire(GoalEvent.Accept, text, null);

    /// <summary>Refuses the goal before taking it on (pending or recalling → rejected).</summary>
    public bool SetRejected(string text = "") => Fire(GoalEvent.Reject, text, null);

    /// <summary>Ends an active or preempting goal as succeeded with <paramref name="result"/>.</summary>
    public bool SetSucceeded(TResult? result = null, string text = "") => Fire(GoalEvent.Succeed, text, result);

    /// <summary>Ends an active or preempting goal as aborted; <paramref name="result"/> (a partial result, if any) goes to the client.</summary>
    public bool SetAborted(TResult? result = null, string text = "") => Fire(GoalEvent.Abort, text, result);

    /// <summary>
    /// Ends the goal as canceled: recalled if it was never taken on, preempted if it was;
    /// <paramref name="result"/> (a partial result, if any) goes to the client.
    /// </summary>
    public bool SetCanceled(TResult? result = null, string text = "") => Fire(GoalEvent.Canceled, text, result);

    /// <summary>Applies <paramref name="trigger"/>; a refusal is logged unless <paramref name="quiet"/>.</summary>
    internal bool Fire(GoalEvent trigger, string? newText, TResult? result, bool quiet = false) =>
        Fire(trigger, newText, result, quiet, out _);

    /// <summary>Applies <paramref name="trigger"/> and says which state it reached; a refusal is logged unless <paramref name="quiet"/>.</summary>
    internal bool Fire(GoalEvent trigger, string? newText, TResult? result, bool quiet, out ActionStatus to)
    {
        bool applied;
        ActionStatus from;
        GoalStatus? ending;
        lock (gate)
        {
            applied = Apply(trigger, newText, out from, out to, out ending);
        }

        if (!applied)
        {
            if (!quiet)
            {
                server.Log.Warn($"Goal {Id} of {ActionName}: {trigger} refused in state {from}.");
            }

            return false;
        }

        AfterTransition(trigger, to, ending, result);
        return true;
    }

    /// <summary>A cancel from outside (a client, a newer goal): pending → recalling, active → preempting. Ended goals ignore it.</summary>
    internal bool RequestCancel(out ActionStatus to) => Fire(GoalEvent.CancelRequest, null, null, quiet: true, out to);

    /// <summary>Takes on a goal whose handler is about to run, unless it was canceled while it waited: then it ends recalled.</summary>
    internal bool Start() =>
        FireDecided(state => state == ActionStatus.RECALLING ? (GoalEvent.Canceled, "canceled before it started") : (GoalEvent.Accept, ""), null, out GoalEvent trigger)
        && trigger == GoalEvent.Accept;

    /// <summary>Ends the handler's goal by its return: canceled with the partial result if a cancel came meanwhile, else succeeded.</summary>
    internal void Finish(TResult result) =>
        FireDecided(state => state == ActionStatus.PREEMPTING ? (GoalEvent.Canceled, "canceled") : (GoalEvent.Succeed, ""), result, out _);

    /// <summary>Ends a goal that can no longer go on (the server stopping, the connection lost) in the nearest legal way.</summary>
    internal void End(string reason)
    {
        // Counted as a cancel request, so a handler that stops by throwing on its token is not taken for a failure.
        Volatile.Write(ref cancelRequested, 1);
        ThreadPool.QueueUserWorkItem(static s => ((CancellationTokenSource)s!).Cancel(), canceled);

        // A goal never taken on is rejected, one taken on is aborted; retried because a handler
        // may take it on between the two attempts.
        while (!GoalTransitions.IsTerminal(Status)
            && !Fire(GoalEvent.Reject, reason, null, quiet: true)
            && !Fire(GoalEvent.Abort, reason, null, quiet: true))
        {
        }
    }

    /// <summary>The goal's entry in the status array.</summary>
    internal GoalStatus Snapshot()
    {
        lock (gate)
        {
            return StatusOf(machine.State);
        }
    }

    /// <summary>
    /// Chooses the event from the current state and applies it under one hold of the gate, so a
    /// cancel arriving meanwhile cannot slip between the look and the leap.
    /// </summary>
    private bool FireDecided(Func<ActionStatus, (GoalEvent Trigger, string Text)> decide, TResult? result, out GoalEvent trigger)
    {
        ActionStatus to;
        bool applied;
        GoalStatus? ending;
        lock (gate)
        {
            (trigger, string text) = decide(machine.State);
            applied = Apply(trigger, text, out _, out to, out ending);
        }

        if (applied)
        {
            AfterTransition(trigger, to, ending, result);
        }

        return applied;
    }

    /// <summary>
    /// The transition itself; the caller holds the gate. A terminal one gives the status its
    /// result is to carry in <paramref name="ending"/> (else <c>null</c>).
    /// </summary>
    private bool Apply(GoalEvent trigger, string? newText, out ActionStatus from, out ActionStatus to, out GoalStatus? ending)
    {
        ending = null;
        if (!machine.TryFire(trigger, out from, out to))
        {
            return false;
        }

        if (newText is not null)
        {
            text = newText;
        }

        if (trigger == GoalEvent.CancelRequest)
        {
            Volatile.Write(ref cancelRequested, 1);
        }

        if (GoalTransitions.IsTerminal(to))
        {
            ending = StatusOf(to);
        }

        return true;
    }

    /// <summary>
    /// What follows a transition, outside the gate: the server publishes the result of a terminal
    /// one and the status array, which reads every goal, so calling it while holding one goal's
    /// gate could deadlock with another. Only one transition is terminal, so the result goes once;
    /// no feedback can follow it, as feedback is refused from the terminal transition on.
    /// </summary>
    private void AfterTransition(GoalEvent trigger, ActionStatus to, GoalStatus? ending, TResult? result)
    {
        if (trigger == GoalEvent.CancelRequest)
        {
            // Not on the caller's thread: token callbacks are user code that may block.
            ThreadPool.QueueUserWorkItem(static s => ((CancellationTokenSource)s!).Cancel(), canceled);
        }

        server.OnGoalChanged(this, to, ending, result);
        if (GoalTransitions.IsTerminal(to))
        {
            completion.TrySetResult(to);
        }
    }

    private GoalStatus StatusOf(ActionStatus status) => new() { goal_id = GoalId, status = (byte)status, text = text };
}

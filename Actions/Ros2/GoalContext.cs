namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;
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
/// <remarks>
/// Each transition is decided by the server's owner, in order with the goals, cancels and
/// publications it handles; a method returns once the owner has decided (no lock is held meanwhile).
/// </remarks>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class GoalContext<TGoal, TFeedback, TResult> : IGoalContext<TGoal, TFeedback, TResult>
    where TGoal : Message
    where TFeedback : Message
    where TResult : Message, new()
{
    private static readonly GoalEvent[] AcceptAndExecute = { GoalEvent.Accept, GoalEvent.Execute };
    private static readonly GoalEvent[] Execute = { GoalEvent.Execute };
    private readonly ServerCore<ActionStatus, GoalEvent> engine;
    private readonly ServerGoal<ActionStatus, GoalEvent> goal;
    private readonly LogSink log;
    private readonly Func<TFeedback, TFeedback> snapshot;

    internal GoalContext(ServerCore<ActionStatus, GoalEvent> engine, LogSink log, ServerGoal<ActionStatus, GoalEvent> goal, TGoal message, Func<TFeedback, TFeedback> snapshot)
    {
        this.snapshot = snapshot;
        this.engine = engine;
        this.log = log;
        this.goal = goal;
        Goal = message;
        goal.Face = this;
    }

    /// <summary>The action's name.</summary>
    public string ActionName => engine.Name;

    /// <summary>The goal's id (the bridge's, <c>action_goal:&lt;action&gt;:&lt;n&gt;</c>).</summary>
    public string GoalId => goal.Id;

    /// <summary>The goal.</summary>
    public TGoal Goal { get; }

    /// <summary>Where the goal stands; <see cref="ActionStatus.STATUS_UNKNOWN"/> until it is accepted or rejected.</summary>
    public ActionStatus Status => goal.State;

    /// <summary>Where the goal stands, in words both dialects share (<see cref="Status"/> is the dialect's own).</summary>
    public GoalState State => NeutralStatus.State(Status);

    /// <inheritdoc />
    Enum IGoalContext<TGoal, TFeedback, TResult>.DialectStatus => Status;

    /// <summary>Fires when the client asks to cancel the goal, or the server stops.</summary>
    public CancellationToken CancellationToken => goal.Token;

    /// <summary>Whether a cancel has been asked for.</summary>
    public bool IsCancelRequested => goal.IsCancelRequested;

    /// <summary>Completes with the terminal status once the goal has ended and its result was sent.</summary>
    public Task<ActionStatus> Completion => goal.Completion;

    /// <summary>
    /// Accepts the goal and starts executing it (unknown → accepted → executing). A cancel that
    /// arrived before this is applied right after, so it is never lost.
    /// </summary>
    public bool SetExecuting() => Wait(SetExecutingAsync());

    /// <summary>
    /// <see cref="SetExecuting"/> without holding a thread while the server decides. On a stopped
    /// server it completes at once with <c>false</c>, as the blocking one returns.
    /// </summary>
    /// <param name="cancellationToken">Stops the wait (with <see cref="OperationCanceledException"/>); the transition, already handed to the server, is still decided.</param>
    public Task<bool> SetExecutingAsync(CancellationToken cancellationToken = default) =>
        DecideAsync(s => new ServerCore<ActionStatus, GoalEvent>.Step(s == ActionStatus.STATUS_UNKNOWN ? AcceptAndExecute : Execute, null), null, cancellationToken);

    /// <summary>
    /// Refuses the goal before it is accepted. Through rosbridge that is aborting it: the ROS 2
    /// goal was accepted before the bridge passed it on, so the client sees it aborted (status 6,
    /// no result). <paramref name="reason"/> goes to the log; rosbridge has no field that carries it.
    /// </summary>
    public bool SetRejected(string reason) => Wait(SetRejectedAsync(reason));

    /// <summary><see cref="SetRejected"/> without holding a thread while the server decides; as <see cref="SetExecutingAsync"/>.</summary>
    /// <param name="reason">Goes to the log.</param>
    /// <param name="cancellationToken">Stops the wait, not the transition.</param>
    public Task<bool> SetRejectedAsync(string reason, CancellationToken cancellationToken = default)
    {
        // Written before the result leaves, so whoever hears the end can read why; only a goal
        // not yet accepted can be refused, and a drop meanwhile is logged as the refusal it prevents.
        if (Status == ActionStatus.STATUS_UNKNOWN)
        {
            log.Info($"Goal {GoalId} of {ActionName} refused: {reason ?? "no reason given"}");
        }

        return DecideAsync(GoalEvent.Reject, null, cancellationToken);
    }

    /// <summary>
    /// Sends feedback, in order with the goal's transitions; refused (and logged) unless the goal is
    /// executing or canceling. The feedback is copied as it is now, so the caller may reuse it at
    /// once; feedback the goal's end overtakes is not sent, so none follows a result.
    /// </summary>
    public bool PublishFeedback(TFeedback feedback)
    {
        // Not waited for: a burst of handlers each waiting for the owner would hold the thread pool's
        // threads the owner needs to answer them.
        if (Status is ActionStatus.STATUS_EXECUTING or ActionStatus.STATUS_CANCELING
            && engine.Feedback(goal, snapshot(feedback)))
        {
            return true;
        }

        log.Warn($"Feedback for goal {GoalId} of {ActionName} refused: the goal is {Status}.");
        return false;
    }

    /// <summary>Ends the goal as succeeded with <paramref name="result"/>.</summary>
    public bool SetSucceeded(TResult result) => Wait(SetSucceededAsync(result));

    /// <summary><see cref="SetSucceeded"/> without holding a thread while the server decides; as <see cref="SetExecutingAsync"/>.</summary>
    /// <param name="result">The result; an empty one if <c>null</c>.</param>
    /// <param name="cancellationToken">Stops the wait, not the transition.</param>
    public Task<bool> SetSucceededAsync(TResult result, CancellationToken cancellationToken = default) =>
        DecideAsync(GoalEvent.Succeed, result ?? new TResult(), cancellationToken);

    /// <summary>
    /// Ends the goal as aborted (status 6). <paramref name="result"/>, a partial result, reaches
    /// the client if given; <paramref name="reason"/> goes to the log, since rosbridge carries no
    /// error text from an advertiser.
    /// </summary>
    public bool SetAborted(TResult? result = null, string? reason = null) => Wait(SetAbortedAsync(result, reason));

    /// <summary><see cref="SetAborted"/> without holding a thread while the server decides; as <see cref="SetExecutingAsync"/>.</summary>
    /// <param name="result">A partial result, if any.</param>
    /// <param name="reason">Goes to the log.</param>
    /// <param name="cancellationToken">Stops the wait, not the transition.</param>
    public Task<bool> SetAbortedAsync(TResult? result = null, string? reason = null, CancellationToken cancellationToken = default)
    {
        // Before the result leaves, as for a refusal.
        if (reason is not null && Status is (ActionStatus.STATUS_EXECUTING or ActionStatus.STATUS_CANCELING))
        {
            log.Info($"Goal {GoalId} of {ActionName} aborted: {reason}");
        }

        return DecideAsync(GoalEvent.Abort, result, cancellationToken);
    }

    /// <summary>Ends a canceling goal as canceled; <paramref name="result"/> (a partial result, if any) goes to the client.</summary>
    public bool SetCanceled(TResult? result = null) => Wait(SetCanceledAsync(result));

    /// <summary><see cref="SetCanceled"/> without holding a thread while the server decides; as <see cref="SetExecutingAsync"/>.</summary>
    /// <param name="result">A partial result, if any.</param>
    /// <param name="cancellationToken">Stops the wait, not the transition.</param>
    public Task<bool> SetCanceledAsync(TResult? result = null, CancellationToken cancellationToken = default) =>
        DecideAsync(GoalEvent.Canceled, result ?? new TResult(), cancellationToken);

    /// <inheritdoc />
    Task<bool> IGoalContext<TGoal, TFeedback, TResult>.SetSucceededAsync(TResult result, CancellationToken cancellationToken) =>
        SetSucceededAsync(result, cancellationToken);

    /// <inheritdoc />
    Task<bool> IGoalContext<TGoal, TFeedback, TResult>.SetCanceledAsync(TResult? result, CancellationToken cancellationToken) =>
        SetCanceledAsync(result, cancellationToken);

    /// <inheritdoc />
    Task<bool> IGoalContext<TGoal, TFeedback, TResult>.SetAbortedAsync(TResult? result, string? reason, CancellationToken cancellationToken) =>
        SetAbortedAsync(result, reason, cancellationToken);

    // The blocking transitions wait here for the async ones. Nothing those await resumes on the
    // caller's context (ConfigureAwait(false) throughout), so a caller on a UI or single-threaded
    // context does not deadlock; the thread is held only until the owner loop decides.
    private static bool Wait(Task<bool> decided) => decided.GetAwaiter().GetResult();

    private Task<bool> DecideAsync(GoalEvent trigger, TResult? result, CancellationToken cancellationToken) =>
        DecideAsync(_ => new ServerCore<ActionStatus, GoalEvent>.Step(new[] { trigger }, null), result, cancellationToken);

    private async Task<bool> DecideAsync(Func<ActionStatus, ServerCore<ActionStatus, GoalEvent>.Step?> choose, TResult? result, CancellationToken cancellationToken)
    {
        ServerCore<ActionStatus, GoalEvent>.Decision decision = await engine.DecideAsync(goal, choose, result, cancellationToken).ConfigureAwait(false);
        if (!decision.Applied)
        {
            log.Warn($"Goal {GoalId} of {ActionName}: {decision.Trigger} refused in state {decision.Reached}.");
        }

        return decision.Applied;
    }
}

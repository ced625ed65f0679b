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
    public bool SetExecuting() =>
        Decide(s => new ServerCore<ActionStatus, GoalEvent>.Step(s == ActionStatus.STATUS_UNKNOWN ? AcceptAndExecute : Execute, null), null);

    /// <summary>
    /// Refuses the goal before it is accepted. Through rosbridge that is aborting it: the ROS 2
    /// goal was accepted before the bridge passed it on, so the client sees it aborted (status 6,
    /// no result). <paramref name="reason"/> goes to the log; rosbridge has no field that carries it.
    /// </summary>
    public bool SetRejected(string reason)
    {
        // Written before the result leaves, so whoever hears the end can read why; only a goal
        // not yet accepted can be refused, and a drop meanwhile is logged as the refusal it prevents.
        if (Status == ActionStatus.STATUS_UNKNOWN)
        {
            log.Info($"Goal {GoalId} of {ActionName} refused: {reason ?? "no reason given"}");
        }

        return Decide(GoalEvent.Reject, null);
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
    public bool SetSucceeded(TResult result) => Decide(GoalEvent.Succeed, result ?? new TResult());

    /// <summary>
    /// Ends the goal as aborted (status 6). <paramref name="result"/>, a partial result, reaches
    /// the client if given; <paramref name="reason"/> goes to the log, since rosbridge carries no
    /// error text from an advertiser.
    /// </summary>
    public bool SetAborted(TResult? result = null, string? reason = null)
    {
        // Before the result leaves, as for a refusal.
        if (reason is not null && Status is (ActionStatus.STATUS_EXECUTING or ActionStatus.STATUS_CANCELING))
        {
            log.Info($"Goal {GoalId} of {ActionName} aborted: {reason}");
        }

        return Decide(GoalEvent.Abort, result);
    }

    /// <summary>Ends a canceling goal as canceled; <paramref name="result"/> (a partial result, if any) goes to the client.</summary>
    public bool SetCanceled(TResult? result = null) => Decide(GoalEvent.Canceled, result ?? new TResult());

    private bool Decide(GoalEvent trigger, TResult? result) =>
        Decide(_ => new ServerCore<ActionStatus, GoalEvent>.Step(new[] { trigger }, null), result);

    private bool Decide(Func<ActionStatus, ServerCore<ActionStatus, GoalEvent>.Step?> choose, TResult? result)
    {
        ServerCore<ActionStatus, GoalEvent>.Decision decision = engine.DecideAsync(goal, choose, result).GetAwaiter().GetResult();
        if (!decision.Applied)
        {
            log.Warn($"Goal {GoalId} of {ActionName}: {decision.Trigger} refused in state {decision.Reached}.");
        }

        return decision.Applied;
    }
}

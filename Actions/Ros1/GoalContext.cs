namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;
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
/// <remarks>
/// Each transition is decided by the server's owner, in order with the goals, cancels and
/// publications it handles; a method that says whether its transition took effect returns once
/// the owner has decided (no lock is held meanwhile). Each has an <c>…Async</c> twin that holds no
/// thread meanwhile, for handlers that are async themselves: a burst of goals whose handlers block
/// would hold the thread-pool threads the owner needs to answer them.
/// </remarks>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class GoalContext<TGoal, TFeedback, TResult> : IGoalContext<TGoal, TFeedback, TResult>
    where TGoal : Message, new()
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    private readonly ActionServer<TGoal, TFeedback, TResult> server;
    private readonly ServerGoal<ActionStatus, GoalEvent> goal;

    internal GoalContext(ActionServer<TGoal, TFeedback, TResult> server, ServerGoal<ActionStatus, GoalEvent> goal, Time stamp, TGoal message)
    {
        this.server = server;
        this.goal = goal;
        Stamp = stamp;
        Goal = message;
        goal.Face = this;
    }

    /// <summary>The action's name.</summary>
    public string ActionName => server.ActionName;

    /// <summary>The goal's identity: the client's id and stamp, or the server's where the client left them empty.</summary>
    public GoalID GoalId => new() { id = Id, stamp = RosTime.Copy(Stamp) };

    /// <summary>The goal.</summary>
    public TGoal Goal { get; }

    /// <summary>Where the goal stands; <see cref="ActionStatus.PENDING"/> until it is accepted or rejected.</summary>
    public ActionStatus Status => goal.State;

    /// <summary>The text of the last transition, as the status array carries it.</summary>
    public string StatusText => goal.Text;

    /// <summary>Where the goal stands, in words both dialects share (<see cref="Status"/> is the dialect's own).</summary>
    public GoalState State => NeutralStatus.State(Status);

    /// <inheritdoc />
    Enum IGoalContext<TGoal, TFeedback, TResult>.DialectStatus => Status;

    /// <inheritdoc />
    string IGoalContext<TGoal, TFeedback, TResult>.GoalId => Id;

    /// <summary>Fires when a client asks to cancel the goal, a newer goal preempts it, the server stops, or its connection to rosbridge is lost.</summary>
    public CancellationToken CancellationToken => goal.Token;

    /// <summary>Whether a cancel has been asked for (the goal is, or was, preempting or recalling).</summary>
    public bool IsCancelRequested => goal.IsCancelRequested;

    /// <summary>Completes with the terminal status once the goal has ended and its result was published.</summary>
    public Task<ActionStatus> Completion => goal.Completion;

    internal string Id => goal.Id;

    internal Time Stamp { get; }

    internal ServerGoal<ActionStatus, GoalEvent> Core => goal;

    /// <summary>
    /// Publishes feedback with the goal's id and current status, in order with the goal's
    /// transitions; refused (and logged) unless the goal is active or preempting. The feedback is
    /// copied as it is now, so the caller may reuse it at once; feedback the goal's end overtakes is
    /// not published, so none follows a result.
    /// </summary>
    public bool PublishFeedback(TFeedback feedback)
    {
        if (feedback is null)
        {
            throw new ArgumentNullException(nameof(feedback));
        }

        // Not waited for: a burst of handlers each waiting for the owner would hold the thread pool's
        // threads the owner needs to answer them.
        if (Status is ActionStatus.ACTIVE or ActionStatus.PREEMPTING
            && server.Engine.Feedback(goal, server.Snapshot(feedback)))
        {
            return true;
        }

        server.Log.Warn($"Feedback for goal {Id} of {ActionName} refused: the goal is {Status}.");
        return false;
    }

    /// <summary>Takes the goal on: pending → active, or recalling → preempting (the cancel stands).</summary>
    public bool SetAccepted(string text = "") => Wait(SetAcceptedAsync(text));

    /// <summary>Refuses the goal before taking it on (pending or recalling → rejected).</summary>
    public bool SetRejected(string text = "") => Wait(SetRejectedAsync(text));

    /// <summary>Ends an active or preempting goal as succeeded with <paramref name="result"/>.</summary>
    public bool SetSucceeded(TResult? result = null, string text = "") => Wait(SetSucceededAsync(result, text));

    /// <summary>Ends an active or preempting goal as aborted; <paramref name="result"/> (a partial result, if any) goes to the client.</summary>
    public bool SetAborted(TResult? result = null, string text = "") => Wait(SetAbortedAsync(result, text));

    /// <summary>
    /// Ends the goal as canceled: recalled if it was never taken on, preempted if it was;
    /// <paramref name="result"/> (a partial result, if any) goes to the client.
    /// </summary>
    public bool SetCanceled(TResult? result = null, string text = "") => Wait(SetCanceledAsync(result, text));

    /// <summary>
    /// <see cref="SetAccepted"/> without holding a thread while the server decides. On a stopped
    /// server it completes at once with <c>false</c>, as the blocking one returns.
    /// </summary>
    /// <param name="text">The status text.</param>
    /// <param name="cancellationToken">Stops the wait (with <see cref="OperationCanceledException"/>); the transition, already handed to the server, is still decided.</param>
    public Task<bool> SetAcceptedAsync(string text = "", CancellationToken cancellationToken = default) =>
        ApplyAsync(GoalEvent.Accept, null, text, cancellationToken);

    /// <summary><see cref="SetRejected"/> without holding a thread while the server decides; as <see cref="SetAcceptedAsync"/>.</summary>
    /// <param name="text">The status text.</param>
    /// <param name="cancellationToken">Stops the wait, not the transition.</param>
    public Task<bool> SetRejectedAsync(string text = "", CancellationToken cancellationToken = default) =>
        ApplyAsync(GoalEvent.Reject, null, text, cancellationToken);

    /// <summary><see cref="SetSucceeded"/> without holding a thread while the server decides; as <see cref="SetAcceptedAsync"/>.</summary>
    /// <param name="result">The result; an empty one if <c>null</c>.</param>
    /// <param name="text">The status text.</param>
    /// <param name="cancellationToken">Stops the wait, not the transition.</param>
    public Task<bool> SetSucceededAsync(TResult? result = null, string text = "", CancellationToken cancellationToken = default) =>
        ApplyAsync(GoalEvent.Succeed, result, text, cancellationToken);

    /// <summary><see cref="SetAborted"/> without holding a thread while the server decides; as <see cref="SetAcceptedAsync"/>.</summary>
    /// <param name="result">A partial result, if any.</param>
    /// <param name="text">The status text.</param>
    /// <param name="cancellationToken">Stops the wait, not the transition.</param>
    public Task<bool> SetAbortedAsync(TResult? result = null, string text = "", CancellationToken cancellationToken = default) =>
        ApplyAsync(GoalEvent.Abort, result, text, cancellationToken);

    /// <summary><see cref="SetCanceled"/> without holding a thread while the server decides; as <see cref="SetAcceptedAsync"/>.</summary>
    /// <param name="result">A partial result, if any.</param>
    /// <param name="text">The status text.</param>
    /// <param name="cancellationToken">Stops the wait, not the transition.</param>
    public Task<bool> SetCanceledAsync(TResult? result = null, string text = "", CancellationToken cancellationToken = default) =>
        ApplyAsync(GoalEvent.Canceled, result, text, cancellationToken);

    /// <inheritdoc />
    bool IGoalContext<TGoal, TFeedback, TResult>.SetSucceeded(TResult result) => SetSucceeded(result);

    /// <inheritdoc />
    bool IGoalContext<TGoal, TFeedback, TResult>.SetCanceled(TResult? result) => SetCanceled(result);

    /// <inheritdoc />
    bool IGoalContext<TGoal, TFeedback, TResult>.SetAborted(TResult? result, string? reason) => SetAborted(result, reason ?? "");

    /// <inheritdoc />
    Task<bool> IGoalContext<TGoal, TFeedback, TResult>.SetSucceededAsync(TResult result, CancellationToken cancellationToken) =>
        SetSucceededAsync(result, "", cancellationToken);

    /// <inheritdoc />
    Task<bool> IGoalContext<TGoal, TFeedback, TResult>.SetCanceledAsync(TResult? result, CancellationToken cancellationToken) =>
        SetCanceledAsync(result, "", cancellationToken);

    /// <inheritdoc />
    Task<bool> IGoalContext<TGoal, TFeedback, TResult>.SetAbortedAsync(TResult? result, string? reason, CancellationToken cancellationToken) =>
        SetAbortedAsync(result, reason ?? "", cancellationToken);

    /// <summary>
    /// Applies <paramref name="trigger"/> if actionlib's state machine allows it from where the
    /// goal stands when the server decides, and says the state it reached: what a caller needs to
    /// react to its own transition (accepting a recalling goal reaches preempting, not active).
    /// A refusal is logged and changes nothing; <paramref name="reached"/> is then where the goal stands.
    /// </summary>
    /// <param name="trigger">The transition.</param>
    /// <param name="result">The result a terminal transition publishes; an empty one if <c>null</c>.</param>
    /// <param name="text">The status text the transition sets; <c>null</c> keeps the last one.</param>
    /// <param name="reached">The state after the transition.</param>
    public bool Apply(GoalEvent trigger, TResult? result, string? text, out ActionStatus reached)
    {
        ServerCore<ActionStatus, GoalEvent>.Decision decision = WaitFor(DecideAsync(trigger, result, text, CancellationToken.None));
        reached = decision.Reached;
        return decision.Applied;
    }

    /// <summary>
    /// Moves the goal to <paramref name="status"/> by the one transition that leads there from
    /// where it stands when the server decides; refused (and logged) if none does. Already there,
    /// it changes nothing and returns <c>true</c>.
    /// </summary>
    /// <param name="status">The state to reach.</param>
    /// <param name="result">The result a terminal transition publishes; an empty one if <c>null</c>.</param>
    /// <param name="text">The status text the transition sets; <c>null</c> keeps the last one.</param>
    public bool MoveTo(ActionStatus status, TResult? result = null, string? text = null) => Wait(MoveToAsync(status, result, text));

    /// <summary><see cref="MoveTo"/> without holding a thread while the server decides; as <see cref="SetAcceptedAsync"/>.</summary>
    /// <param name="status">The state to reach.</param>
    /// <param name="result">The result a terminal transition publishes; an empty one if <c>null</c>.</param>
    /// <param name="text">The status text the transition sets; <c>null</c> keeps the last one.</param>
    /// <param name="cancellationToken">Stops the wait, not the transition.</param>
    public async Task<bool> MoveToAsync(ActionStatus status, TResult? result = null, string? text = null, CancellationToken cancellationToken = default)
    {
        ServerCore<ActionStatus, GoalEvent>.Decision decision = await server.Engine.DecideAsync(
            goal,
            from => from == status ? new ServerCore<ActionStatus, GoalEvent>.Step(Array.Empty<GoalEvent>(), null)
                : GoalTransitions.TryFindEvent(from, status, out GoalEvent trigger) ? new ServerCore<ActionStatus, GoalEvent>.Step(new[] { trigger }, text)
                : null,
            result,
            cancellationToken).ConfigureAwait(false);
        if (!decision.Applied)
        {
            server.Log.Warn($"Goal {Id} of {ActionName}: no transition leads from {decision.Reached} to {status}; refused.");
        }

        return decision.Applied;
    }

    // The blocking transitions wait here for the async ones. Nothing those await resumes on the
    // caller's context (ConfigureAwait(false) throughout), so a caller on a UI or single-threaded
    // context does not deadlock; the thread is held only until the owner loop decides.
    private static bool Wait(Task<bool> decided) => decided.GetAwaiter().GetResult();

    private static ServerCore<ActionStatus, GoalEvent>.Decision WaitFor(Task<ServerCore<ActionStatus, GoalEvent>.Decision> decided) =>
        decided.GetAwaiter().GetResult();

    private async Task<bool> ApplyAsync(GoalEvent trigger, TResult? result, string? text, CancellationToken cancellationToken) =>
        (await DecideAsync(trigger, result, text, cancellationToken).ConfigureAwait(false)).Applied;

    // The one path every transition takes: decided by the owner loop, a refusal logged.
    private async Task<ServerCore<ActionStatus, GoalEvent>.Decision> DecideAsync(GoalEvent trigger, TResult? result, string? text, CancellationToken cancellationToken)
    {
        ServerCore<ActionStatus, GoalEvent>.Decision decision = await server.Engine.DecideAsync(
            goal,
            _ => new ServerCore<ActionStatus, GoalEvent>.Step(new[] { trigger }, text),
            result,
            cancellationToken).ConfigureAwait(false);
        if (!decision.Applied)
        {
            server.Log.Warn($"Goal {Id} of {ActionName}: {trigger} refused in state {decision.Reached}.");
        }

        return decision;
    }
}

namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// One actionlib goal sent by an <see cref="ActionClient{TGoal, TFeedback, TResult}"/>: its id,
/// where the server says it stands, its feedback and its result — each matched to it by id.
/// The ROS 2 <c>GoalHandle</c> has the same members; each is <c>null</c> where its dialect has no such thing.
/// </summary>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class GoalHandle<TFeedback, TResult> : IGoalHandle<TFeedback, TResult>
    where TResult : class
{
    private readonly GoalHandleCore<TFeedback, GoalResult<TResult>> core = new();
    private readonly Func<GoalHandle<TFeedback, TResult>, Task> cancel;
    private readonly GoalStateCell<ActionStatus> state = new(ActionStatus.PENDING, "");

    internal GoalHandle(string goalId, DateTime stamp, Func<GoalHandle<TFeedback, TResult>, Task> cancel)
    {
        GoalId = goalId;
        Stamp = stamp;
        this.cancel = cancel;
    }

    /// <summary>The goal's id (its <c>goal_id.id</c>), chosen by the client and unique.</summary>
    public string GoalId { get; }

    /// <summary>The goal's stamp (<c>goal_id.stamp</c>), in UTC; what a cancel by time compares. Never <c>null</c> in ROS 1.</summary>
    public DateTime? Stamp { get; }

    /// <summary>
    /// Where the goal stands: <see cref="ActionStatus.PENDING"/> until the server reports
    /// otherwise, then what its status and feedback say, and finally the terminal status of the
    /// result. It is terminal exactly when <see cref="Result"/> has completed.
    /// </summary>
    public ActionStatus Status => state.State;

    /// <summary>The server's text for the current status (or the client's reason, for <see cref="ActionStatus.LOST"/>); empty until it says one, never <c>null</c> in ROS 1.</summary>
    public string? StatusText => state.Text;

    /// <summary>Where the goal stands, in words both dialects share (<see cref="Status"/> is the dialect's own).</summary>
    public GoalState State => NeutralStatus.State(Status);

    /// <inheritdoc />
    Enum IGoalHandle<TFeedback, TResult>.DialectStatus => Status;

    /// <inheritdoc />
    Task<IGoalResult<TResult>> IGoalHandle<TFeedback, TResult>.Result => core.OutcomeAs<IGoalResult<TResult>>();

    /// <summary>Completes with the goal's end. It never fails: a missing server or a lost connection ends the goal <see cref="ActionStatus.LOST"/>.</summary>
    public Task<GoalResult<TResult>> Result => core.Outcome;

    /// <summary>Awaits the goal's end for at most <paramref name="timeout"/>.</summary>
    /// <exception cref="RosTimeoutException">The goal had not ended by then; it goes on.</exception>
    public Task<GoalResult<TResult>> GetResultAsync(TimeSpan timeout, CancellationToken cancellationToken = default) =>
        core.WaitAsync(timeout, GoalId, cancellationToken);

    /// <inheritdoc />
    Task<IGoalResult<TResult>> IGoalHandle<TFeedback, TResult>.GetResultAsync(TimeSpan timeout, CancellationToken cancellationToken) =>
        core.WaitAsAsync<IGoalResult<TResult>>(timeout, GoalId, cancellationToken);

    /// <summary>
    /// The feedback as it arrives, ending when the goal ends. Meant for one reader; a reader that
    /// falls more than 1,024 messages behind loses the oldest.
    /// </summary>
    public IAsyncEnumerable<TFeedback> ReadFeedbackAsync(CancellationToken cancellationToken = default) =>
        core.ReadFeedbackAsync(cancellationToken);

    /// <summary>
    /// Asks the server to cancel this goal (a <c>GoalID</c> with its id and a zero stamp on
    /// <c>&lt;action&gt;/cancel</c>). The goal then ends <see cref="ActionStatus.PREEMPTED"/> or
    /// <see cref="ActionStatus.RECALLED"/> — or as it ended first; await <see cref="Result"/>.
    /// A goal still waiting for a server ends <see cref="ActionStatus.RECALLED"/> at once.
    /// </summary>
    /// <returns>A task that completes when the cancel has been written to the connection.</returns>
    public Task CancelAsync(CancellationToken cancellationToken = default)
    {
        cancellationToken.ThrowIfCancellationRequested();
        return core.IsDone ? Task.CompletedTask : cancel(this);
    }

    /// <summary>Takes a status the client's engine decided, on the goal's queue (a status it cannot reach is older, and is ignored).</summary>
    internal void SetStatus(ActionStatus value, string reason) => state.TryAdvance(value, reason, GoalTransitions.CanReach);

    internal void AddFeedback(TFeedback feedback) => core.AddFeedback(feedback);

    internal void Complete(GoalResult<TResult> result)
    {
        // The end first, then the result: a reader who sees a terminal status finds the result complete soon after, never the reverse.
        state.End(result.Status, result.StatusText ?? "");
        core.Complete(result);
    }
}

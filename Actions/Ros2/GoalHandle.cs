namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// One ROS 2 goal sent by an <see cref="ActionClient{TGoal, TFeedback, TResult}"/>: its id,
/// where it stands, its feedback and its result. The ROS 1 <c>GoalHandle</c> has the same
/// members; each is <c>null</c> where its dialect has no such thing.
/// </summary>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class GoalHandle<TFeedback, TResult> : IGoalHandle<TFeedback, TResult>
    where TResult : class
{
    private readonly GoalHandleCore<TFeedback, GoalResult<TResult>> core = new();
    private readonly Func<GoalHandle<TFeedback, TResult>, Task> cancel;
    private readonly GoalStateCell<ActionStatus> state = new(ActionStatus.STATUS_UNKNOWN, null);

    internal GoalHandle(string goalId, Func<GoalHandle<TFeedback, TResult>, Task> cancel)
    {
        GoalId = goalId;
        this.cancel = cancel;
    }

    /// <summary>The goal's id, known from the moment it was sent.</summary>
    public string GoalId { get; }

    /// <summary>Always <c>null</c>: rosbridge's action operations carry no goal stamp (ROS 1's goal id has one).</summary>
#pragma warning disable CA1822 // Instance members, so both dialects' handles have the same shape.
    public DateTime? Stamp => null;

    /// <summary>Always <c>null</c>: a ROS 2 goal's status, as rosbridge's action operations carry it, has no text (ROS 1's has).</summary>
    public string? StatusText => null;
#pragma warning restore CA1822

    /// <summary>
    /// Where the goal stands as far as the client can tell: unknown until the first feedback
    /// (rosbridge sends no acceptance), then executing, canceling once a cancel was sent, and
    /// finally the terminal status of the result.
    /// </summary>
    public ActionStatus Status => state.State;

    /// <summary>Where the goal stands, in words both dialects share (<see cref="Status"/> is the dialect's own).</summary>
    public GoalState State => NeutralStatus.State(Status);

    /// <inheritdoc />
    Enum IGoalHandle<TFeedback, TResult>.DialectStatus => Status;

    /// <inheritdoc />
    Task<IGoalResult<TResult>> IGoalHandle<TFeedback, TResult>.Result => core.OutcomeAs<IGoalResult<TResult>>();

    /// <summary>Completes with the goal's end. It never fails: a refusal or a lost connection is an aborted result with an error.</summary>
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
    /// Asks the server to cancel the goal; <see cref="Status"/> is canceling from now on. The goal
    /// then ends as canceled — or succeeded or aborted, if it finished first; await
    /// <see cref="Result"/> for that.
    /// </summary>
    /// <returns>A task that completes when the cancel was handed to the connection.</returns>
    public Task CancelAsync(CancellationToken cancellationToken = default)
    {
        cancellationToken.ThrowIfCancellationRequested();
        if (core.IsDone)
        {
            return Task.CompletedTask;
        }

        // Marked here, so the caller reads it at once; the engine decides the same when it handles
        // the cancel, and a feedback it handled before cannot move the goal back to executing.
        state.TryAdvance(ActionStatus.STATUS_CANCELING, null, GoalTransitions.CanReach);
        return cancel(this);
    }

    internal void SetStatus(ActionStatus value) => state.TryAdvance(value, null, GoalTransitions.CanReach);

    internal void AddFeedback(TFeedback feedback) => core.AddFeedback(feedback);

    /// <summary>Ends the goal with <paramref name="result"/>: the engine decides the end once, so nothing races it.</summary>
    internal void Complete(GoalResult<TResult> result)
    {
        state.End(result.Status, null);
        core.Complete(result);
    }
}

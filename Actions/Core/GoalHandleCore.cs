namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Collections.Generic;
using System.Runtime.CompilerServices;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;

/// <summary>
/// What a client-side goal handle of either dialect needs: a feedback stream that never grows
/// without bound, a result that completes once, and waits that end by timeout or token.
/// </summary>
internal sealed class GoalHandleCore<TFeedback, TOutcome>
{
    // A reader that falls behind loses the oldest feedback, never the result.
    private const int FeedbackCapacity = 1024;

    private readonly Channel<TFeedback> feedback = Channel.CreateBounded<TFeedback>(
        new BoundedChannelOptions(FeedbackCapacity) { FullMode = BoundedChannelFullMode.DropOldest, SingleWriter = true });

    private readonly TaskCompletionSource<TOutcome> outcome = new(TaskCreationOptions.RunContinuationsAsynchronously);

    // The outcome as the dialect-neutral interface sees it, made once on first use.
    private Task? view;

    public Task<TOutcome> Outcome => outcome.Task;

    /// <summary>
    /// The outcome through an interface it implements (<c>IGoalResult</c>): one task for every
    /// caller, as <see cref="Outcome"/> is (a task of a record is no task of its interface).
    /// </summary>
    public Task<TView> OutcomeAs<TView>()
        where TView : class
    {
        if (Volatile.Read(ref view) is null)
        {
            Interlocked.CompareExchange(ref view, Upcast<TView>(outcome.Task), null);
        }

        return (Task<TView>)view!;
    }

    public bool IsDone => outcome.Task.IsCompleted;

    public void AddFeedback(TFeedback value) => feedback.Writer.TryWrite(value);

    public bool Complete(TOutcome value)
    {
        if (!outcome.TrySetResult(value))
        {
            return false;
        }

        feedback.Writer.TryComplete();
        return true;
    }

    public async IAsyncEnumerable<TFeedback> ReadFeedbackAsync([EnumeratorCancellation] CancellationToken cancellationToken)
    {
        while (await feedback.Reader.WaitToReadAsync(cancellationToken).ConfigureAwait(false))
        {
            while (feedback.Reader.TryRead(out TFeedback? item))
            {
                yield return item;
            }
        }
    }

    public async Task<TView> WaitAsAsync<TView>(TimeSpan timeout, string goalId, CancellationToken cancellationToken)
        where TView : class =>
        (TView)(object)(await WaitAsync(timeout, goalId, cancellationToken).ConfigureAwait(false))!;

    public async Task<TOutcome> WaitAsync(TimeSpan timeout, string goalId, CancellationToken cancellationToken)
    {
        using var wait = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken);
        wait.CancelAfter(timeout);
        var stopped = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        using (wait.Token.Register(static s => ((TaskCompletionSource<bool>)s!).TrySetResult(true), stopped))
        {
            if (await Task.WhenAny(outcome.Task, stopped.Task).ConfigureAwait(false) == outcome.Task)
            {
                return await outcome.Task.ConfigureAwait(false);
            }
        }

        cancellationToken.ThrowIfCancellationRequested();
        throw new RosTimeoutException($"Goal {goalId} did not end within {timeout.TotalSeconds:0.###} s.");
    }

    private static async Task<TView> Upcast<TView>(Task<TOutcome> task)
        where TView : class =>
        (TView)(object)(await task.ConfigureAwait(false))!;
}

namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// The one owner of an action client's goals, for either dialect. Everything that can change a
/// goal — a send, a status report, a feedback, a result, a cancel, a watchdog tick, a dropped,
/// reopened or closed connection, disposal — is an event on one <see cref="OwnerLoop{TEvent}"/>,
/// and every way a goal ends is decided there: by its result, a cancel before it was sent, a
/// server that was never heard, went silent or stopped listing it, a drop, or disposal. The goal
/// table needs no lock; the receivers hear of each decision on the goal's own queue, so no user
/// code runs on the loop.
/// </summary>
/// <remarks>
/// Server liveness has one clock: the <see cref="TimeProvider"/> timestamp stamped on a status
/// report when it arrives (before it waits its turn on the loop), compared on the loop with the
/// same provider's time.
/// </remarks>
internal sealed class ClientEngine<TState, TGoal, TFeedback, TResult>
    where TState : struct, Enum
    where TResult : class
{
    // How many server timeouts of silence end the goals under way: a busy client reads status
    // late, and taking a live server for gone ends goals that would have succeeded.
    public const int SilenceFactor = 5;

    private static readonly TimeSpan ShortestTick = TimeSpan.FromMilliseconds(50);

    private readonly ClientDialect<TState> dialect;
    private readonly IClientWire<TState, TGoal, TFeedback, TResult> wire;
    private readonly LogSink log;
    private readonly string name;
    private readonly OwnerLoop<Event> loop;

    // The loop's own state.
    private readonly Dictionary<string, ClientGoal<TState, TGoal, TFeedback, TResult>> goals = new(StringComparer.Ordinal);
    private readonly List<TaskCompletionSource<bool>> serverWaiters = new();
    private int lostConnection = -1;
    private bool closed;
    private string closeReason = "";

    // Published by the loop for readers on any thread.
    private long heardAt;
    private int activeGoals;
    private long serverTimeoutTicks = TimeSpan.FromSeconds(1).Ticks;

    // Set by the caller's thread: started once; disposed refuses new goals at once.
    private int started;
    private int disposed;
    private ITimer? watchdog;

    public ClientEngine(ClientDialect<TState> dialect, IClientWire<TState, TGoal, TFeedback, TResult> wire, LogSink log, string name, TimeProvider? time = null)
    {
        this.dialect = dialect;
        this.wire = wire;
        this.log = log;
        this.name = name;
        Time = time ?? TimeProvider.System;
        loop = new OwnerLoop<Event>(HandleAsync, (e, error) => log.Error($"The action client {name} failed to handle {e.GetType().Name}.", error));
    }

    public TimeProvider Time { get; }

    public ClientDialect<TState> Dialect => dialect;

    public LogSink Log => log;

    public string Name => name;

    public bool IsDisposed => Volatile.Read(ref disposed) != 0;

    /// <summary>How long to wait to hear from a server (see the ROS 1 client's <c>ServerTimeout</c>).</summary>
    public TimeSpan ServerTimeout
    {
        get => TimeSpan.FromTicks(Interlocked.Read(ref serverTimeoutTicks));
        set => Interlocked.Exchange(ref serverTimeoutTicks, value.Ticks);
    }

    /// <summary>Goals sent and not yet ended, as the loop last counted them.</summary>
    public int ActiveGoals => Volatile.Read(ref activeGoals);

    /// <summary>Whether a status report arrived within <see cref="ServerTimeout"/> (on a connection not since lost).</summary>
    public bool IsServerHeard => HeardRecently(Time.GetTimestamp());

    /// <summary>Completes when the loop has handled every event posted before (tests step with it).</summary>
    public Task WhenIdleAsync() => loop.WhenIdleAsync();

    /// <summary>Ends once disposal was handled.</summary>
    public Task Completion => loop.Completion;

    /// <summary>Starts the wire (and the watchdog, for a dialect that waits for its server); once.</summary>
    public void Start()
    {
        if (IsDisposed)
        {
            throw new ObjectDisposedException(name);
        }

        if (Interlocked.Exchange(ref started, 1) != 0)
        {
            return;
        }

        wire.Start(this);
        if (dialect.WaitsForServer)
        {
            // ROS 1 has no goodbye: a server that vanishes just stops publishing its status.
            TimeSpan period = TimeSpan.FromTicks(Math.Max(ServerTimeout.Ticks / 4, ShortestTick.Ticks));
            watchdog = Time.CreateTimer(static s => ((ClientEngine<TState, TGoal, TFeedback, TResult>)s!).loop.Post(new Tick()), this, period, period);
        }
    }

    /// <summary>Hands a new goal to the loop. <paramref name="reconnecting"/>: the socket was reconnecting when it was sent.</summary>
    public void Send(ClientGoal<TState, TGoal, TFeedback, TResult> goal, bool reconnecting)
    {
        if (!loop.Post(new SendGoal(goal, reconnecting)))
        {
            // Disposed while it was being made.
            Deliver(goal, dialect.Lost, Disposed, null);
        }
    }

    /// <summary>Asks for <paramref name="request"/>; completes when the wire wrote it (at once if no server had to hear of it).</summary>
    public Task CancelAsync(CancelRequest request)
    {
        var written = new TaskCompletionSource<Task>(TaskCreationOptions.RunContinuationsAsynchronously);
        if (!loop.Post(new Cancel(request, written)))
        {
            return Task.CompletedTask;
        }

        return written.Task.Unwrap();
    }

    /// <summary>Completes with <c>true</c> at the next status report, or at once if one came within the server timeout; <c>false</c> on disposal.</summary>
    public Task<bool> NextServerReportAsync(CancellationToken cancellationToken)
    {
        var heard = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        if (cancellationToken.CanBeCanceled)
        {
            // The registration outlives no wait: a canceled waiter is pruned at the next tick or report.
            cancellationToken.Register(static s => ((TaskCompletionSource<bool>)s!).TrySetCanceled(), heard);
        }

        if (!loop.Post(new AwaitServer(heard)))
        {
            heard.TrySetResult(false);
        }

        return heard.Task;
    }

    /// <summary>The wire heard a status report (stamped now, with the connection it came on).</summary>
    public void PostStatus(IReadOnlyList<StatusEntry<TState>> entries, int connection) =>
        loop.Post(new StatusReport(entries, connection, Time.GetTimestamp()));

    /// <summary>The wire heard a feedback; <paramref name="state"/> is what it reports, if it reports one.</summary>
    public void PostFeedback(string goalId, TState? state, string text, TFeedback message) =>
        loop.Post(new Feedback(goalId, state, text, message));

    /// <summary>The wire heard a result.</summary>
    public void PostResult(string goalId, TState state, string text, TResult? message) =>
        loop.Post(new Result(goalId, state, text, message));

    /// <summary>The wire could not send a goal it was handed (caught unsent by a break).</summary>
    public void PostSendFailed(ClientGoal<TState, TGoal, TFeedback, TResult> goal, string reason) =>
        loop.Post(new SendFailed(goal, reason));

    /// <summary>A connection opened (the first, or after a break).</summary>
    public void PostConnected() => loop.Post(new Connected());

    /// <summary>The connection broke; the socket reconnects. <paramref name="connection"/> is the number of the one that broke.</summary>
    public void PostConnectionLost(string reason, int connection) => loop.Post(new ConnectionLost(reason, connection));

    /// <summary>The connection could not be opened: the goals waiting for it end with <paramref name="reason"/>.</summary>
    public void PostConnectFailed(string reason) => loop.Post(new ConnectFailed(reason));

    /// <summary>The socket closed: nothing more will be heard.</summary>
    public void PostClosed(string reason) => loop.Post(new Closed(reason));

    /// <summary>Refuses new goals at once; the loop then ends the live ones, stops the wire and ends.</summary>
    public void Dispose()
    {
        if (Interlocked.Exchange(ref disposed, 1) != 0)
        {
            return;
        }

        watchdog?.Dispose();
        loop.Post(new Disposing());
        loop.Complete();
    }

    private const string Disposed = "the action client was disposed";

    private ValueTask HandleAsync(Event e)
    {
        switch (e)
        {
            case SendGoal send:
                OnSend(send.Goal, send.Reconnecting);
                break;
            case SendFailed failed:
                End(failed.Goal, dialect.Lost, failed.Reason);
                break;
            case StatusReport report:
                OnStatus(report);
                break;
            case Feedback feedback:
                OnFeedback(feedback);
                break;
            case Result result:
                OnResult(result);
                break;
            case Cancel cancel:
                OnCancel(cancel);
                break;
            case AwaitServer wait:
                if (HeardRecently(Time.GetTimestamp()))
                {
                    wait.Heard.TrySetResult(true);
                }
                else
                {
                    serverWaiters.Add(wait.Heard);
                }

                break;
            case Tick:
                OnTick();
                break;
            case Connected:
                OnConnected();
                break;
            case ConnectionLost lost:
                // A status heard on the broken connection says nothing about the next one: goals
                // wait for the server to be heard again before they are sent.
                lostConnection = Math.Max(lostConnection, lost.Connection);
                Volatile.Write(ref heardAt, 0);
                EndAll(lost.Reason);
                break;
            case ConnectFailed failed:
                EndAll(failed.Reason);
                break;
            case Closed close:
                closed = true;
                closeReason = close.Reason;
                watchdog?.Dispose();
                Volatile.Write(ref heardAt, 0);
                EndAll(close.Reason);
                break;
            case Disposing:
                EndAll(Disposed);
                foreach (TaskCompletionSource<bool> waiter in serverWaiters)
                {
                    waiter.TrySetResult(false);
                }

                serverWaiters.Clear();
                wire.Stop();
                break;
        }

        return default;
    }

    private void OnSend(ClientGoal<TState, TGoal, TFeedback, TResult> goal, bool reconnecting)
    {
        if (closed)
        {
            Deliver(goal, dialect.Lost, closeReason, null);
            return;
        }

        if (reconnecting && dialect.WaitsForServer)
        {
            // Held for the next connection, it would reach a server that may have restarted and
            // forgotten everything, while this side could not tell it from a lost goal: like a
            // goal caught unsent by the break, it ends LOST and is never sent.
            Deliver(goal, dialect.Lost, "the connection to rosbridge was lost and the socket is reconnecting; the goal was not sent", null);
            return;
        }

        goals.Add(goal.Id, goal);
        PublishCount();
        long now = Time.GetTimestamp();
        if (!dialect.WaitsForServer || HeardRecently(now))
        {
            Hand(goal);
        }
        else if (wire.IsConnected)
        {
            // The wait for the server starts once the connection is open, not while it opens.
            goal.WaitingSince = now;
        }
    }

    /// <summary>Hands a goal to the wire; a goal the wire refuses ends at once.</summary>
    private void Hand(ClientGoal<TState, TGoal, TFeedback, TResult> goal)
    {
        goal.Sent = true;
        if (wire.Send(goal) is string refused)
        {
            End(goal, dialect.Lost, refused);
        }
    }

    private void OnStatus(StatusReport report)
    {
        if (report.Connection <= lostConnection || closed)
        {
            // It waited in the queue past a break: it must not send a goal made since.
            return;
        }

        Volatile.Write(ref heardAt, report.ArrivedAt == 0 ? 1 : report.ArrivedAt);
        foreach (TaskCompletionSource<bool> waiter in serverWaiters)
        {
            waiter.TrySetResult(true);
        }

        serverWaiters.Clear();

        // One pass over the report and one over the table: a large status array costs linear work.
        var reported = new Dictionary<string, StatusEntry<TState>>(report.Entries.Count, StringComparer.Ordinal);
        foreach (StatusEntry<TState> entry in report.Entries)
        {
            reported[entry.GoalId] = entry;
        }

        List<ClientGoal<TState, TGoal, TFeedback, TResult>>? unsent = null;
        List<ClientGoal<TState, TGoal, TFeedback, TResult>>? unlisted = null;
        TimeSpan grace = ServerTimeout;
        foreach (ClientGoal<TState, TGoal, TFeedback, TResult> goal in goals.Values)
        {
            if (!goal.Sent)
            {
                (unsent ??= new()).Add(goal);
            }
            else if (reported.TryGetValue(goal.Id, out StatusEntry<TState> entry))
            {
                goal.MissingSince = 0;
                goal.Listed = true;
                Advance(goal, entry.State, entry.Text);
            }
            else if (goal.Listed)
            {
                // The server dropped a goal whose result we never saw (it restarted, or the
                // result went astray): give the result a grace period, then stop waiting.
                if (goal.MissingSince == 0)
                {
                    goal.MissingSince = report.ArrivedAt;
                }
                else if (Elapsed(goal.MissingSince, report.ArrivedAt) > grace)
                {
                    (unlisted ??= new()).Add(goal);
                }
            }
        }

        foreach (ClientGoal<TState, TGoal, TFeedback, TResult> goal in unsent ?? new())
        {
            Hand(goal);
        }

        foreach (ClientGoal<TState, TGoal, TFeedback, TResult> goal in unlisted ?? new())
        {
            End(goal, dialect.Lost, dialect.NoLongerListed(goal.Id));
        }
    }

    private void OnFeedback(Feedback feedback)
    {
        // Another client's goal, or one of ours that has ended.
        if (!goals.TryGetValue(feedback.GoalId, out ClientGoal<TState, TGoal, TFeedback, TResult>? goal))
        {
            return;
        }

        if ((feedback.State ?? dialect.FeedbackImplies) is TState state)
        {
            Advance(goal, state, feedback.Text);
        }

        TFeedback message = feedback.Message;
        goal.Queue.Post(() => goal.Receiver.OnFeedback(message));
    }

    private void OnResult(Result result)
    {
        if (!goals.TryGetValue(result.GoalId, out ClientGoal<TState, TGoal, TFeedback, TResult>? goal))
        {
            return;
        }

        (TState state, string text) = dialect.EndOfResult(result.State, result.Text);
        End(goal, state, text, result.Message);
    }

    /// <summary>Cancels by actionlib's rules: goals not yet sent end here; the rest is the server's to decide.</summary>
    private void OnCancel(Cancel cancel)
    {
        CancelRequest request = cancel.Request;
        var unsent = new List<ClientGoal<TState, TGoal, TFeedback, TResult>>();
        bool live = false;
        foreach (ClientGoal<TState, TGoal, TFeedback, TResult> goal in goals.Values)
        {
            if (!request.Matches(goal.Id, goal.Stamp))
            {
                continue;
            }

            if (!goal.Sent)
            {
                unsent.Add(goal);
            }
            else
            {
                live = true;
                if (dialect.CancelRequested is TState canceling)
                {
                    Advance(goal, canceling, "");
                }
            }
        }

        foreach (ClientGoal<TState, TGoal, TFeedback, TResult> goal in unsent)
        {
            End(goal, dialect.Recalled, "canceled before it was sent to a server");
        }

        // Only a request for one unsent goal needs nothing from the server; one for a goal of ours
        // that has ended needs nothing either, in a dialect that cancels by id only.
        if (request.IsOneGoal && (unsent.Count == 1 || (!live && !dialect.WaitsForServer)))
        {
            cancel.Written.TrySetResult(Task.CompletedTask);
            return;
        }

        try
        {
            cancel.Written.TrySetResult(wire.Cancel(request));
        }
#pragma warning disable CA1031 // The caller's task carries the failure.
        catch (Exception e)
#pragma warning restore CA1031
        {
            cancel.Written.TrySetResult(Task.FromException(e));
        }
    }

    private void OnTick()
    {
        serverWaiters.RemoveAll(static w => w.Task.IsCompleted);
        long now = Time.GetTimestamp();
        long heard = Volatile.Read(ref heardAt);
        TimeSpan timeout = ServerTimeout;
        if (heard != 0 && Elapsed(heard, now) >= TimeSpan.FromTicks(SilenceFactor * timeout.Ticks))
        {
            EndAll(dialect.Silent(TimeSpan.FromTicks(SilenceFactor * timeout.Ticks)));
            return;
        }

        List<ClientGoal<TState, TGoal, TFeedback, TResult>>? expired = null;
        foreach (ClientGoal<TState, TGoal, TFeedback, TResult> goal in goals.Values)
        {
            if (!goal.Sent && goal.WaitingSince != 0 && Elapsed(goal.WaitingSince, now) >= timeout)
            {
                (expired ??= new()).Add(goal);
            }
        }

        foreach (ClientGoal<TState, TGoal, TFeedback, TResult> goal in expired ?? new())
        {
            End(goal, dialect.Lost, dialect.NoServer);
        }
    }

    private void OnConnected()
    {
        long now = Time.GetTimestamp();
        foreach (ClientGoal<TState, TGoal, TFeedback, TResult> goal in goals.Values)
        {
            if (!goal.Sent && goal.WaitingSince == 0)
            {
                goal.WaitingSince = now;
            }
        }
    }

    /// <summary>Takes a newer state of a live goal; an older report that arrived late is ignored.</summary>
    private void Advance(ClientGoal<TState, TGoal, TFeedback, TResult> goal, TState state, string text)
    {
        // A terminal state in a report announces the result; the goal ends when the result arrives.
        if (dialect.IsTerminal(state) || EqualityComparer<TState>.Default.Equals(state, goal.State) || !dialect.CanReach(goal.State, state))
        {
            return;
        }

        goal.State = state;
        goal.Queue.Post(() => goal.Receiver.OnStatus(state, text));
    }

    private void EndAll(string reason)
    {
        if (goals.Count == 0)
        {
            return;
        }

        var live = new List<ClientGoal<TState, TGoal, TFeedback, TResult>>(goals.Values);
        foreach (ClientGoal<TState, TGoal, TFeedback, TResult> goal in live)
        {
            End(goal, dialect.Lost, reason);
        }
    }

    private void End(ClientGoal<TState, TGoal, TFeedback, TResult> goal, TState state, string text, TResult? message = null)
    {
        if (!goals.Remove(goal.Id))
        {
            return;
        }

        PublishCount();
        Deliver(goal, state, text, message);
    }

    private static void Deliver(ClientGoal<TState, TGoal, TFeedback, TResult> goal, TState state, string text, TResult? message)
    {
        if (goal.MarkEnded())
        {
            goal.Queue.Post(() => goal.Receiver.OnEnd(state, text, message));
        }
    }

    private void PublishCount() => Volatile.Write(ref activeGoals, goals.Count);

    private bool HeardRecently(long now)
    {
        long at = Volatile.Read(ref heardAt);
        return at != 0 && Elapsed(at, now) < ServerTimeout;
    }

    private TimeSpan Elapsed(long from, long to) => Time.GetElapsedTime(from, to);

    private abstract record Event;

    private sealed record SendGoal(ClientGoal<TState, TGoal, TFeedback, TResult> Goal, bool Reconnecting) : Event;

    private sealed record SendFailed(ClientGoal<TState, TGoal, TFeedback, TResult> Goal, string Reason) : Event;

    private sealed record StatusReport(IReadOnlyList<StatusEntry<TState>> Entries, int Connection, long ArrivedAt) : Event;

    private sealed record Feedback(string GoalId, TState? State, string Text, TFeedback Message) : Event;

    private sealed record Result(string GoalId, TState State, string Text, TResult? Message) : Event;

    private sealed record Cancel(CancelRequest Request, TaskCompletionSource<Task> Written) : Event;

    private sealed record AwaitServer(TaskCompletionSource<bool> Heard) : Event;

    private sealed record Tick : Event;

    private sealed record Connected : Event;

    private sealed record ConnectionLost(string Reason, int Connection) : Event;

    private sealed record ConnectFailed(string Reason) : Event;

    private sealed record Closed(string Reason) : Event;

    private sealed record Disposing : Event;
}

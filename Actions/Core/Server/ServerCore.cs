namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Internal;

/// <summary>
/// The dialect-neutral engine of an action server: one owner loop holds the goal table, the
/// policy (<see cref="ServerPolicy"/>), the order of what is published, the status timers and
/// every way a goal ends. Everything reaches it as an event — a goal or cancel from the wire, a
/// handler's decision, a tick, a lost connection, a stop — handled one at a time, so none of its
/// state needs a lock. User code never runs on the loop: hooks and validators run on the
/// server's user queue, execute delegates on the thread pool, and each posts its outcome back.
/// </summary>
/// <remarks>
/// The dialect (<see cref="ServerDialect{TState, TEvent}"/>) gives the transition table and the
/// events the core fires itself; the wire (<see cref="IServerWire{TState, TEvent}"/>) publishes
/// results and feedback; a dialect that publishes more about its goals (actionlib's status
/// array) gives an <see cref="IServerStatus{TState, TEvent}"/>, which the core tells of each
/// change and which keeps what that publication needs. Time comes from the injected
/// <see cref="TimeProvider"/>, so tests step it by hand.
/// </remarks>
internal sealed class ServerCore<TState, TEvent> : IServerStatusHost<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    private static readonly EqualityComparer<TEvent> Events = EqualityComparer<TEvent>.Default;

    private readonly ServerDialect<TState, TEvent> dialect;
    private readonly ServerHandlers<TState, TEvent> handlers;
    private readonly IServerWire<TState, TEvent> wire;
    private readonly TimeProvider time;
    private readonly LogSink log;
    private readonly SerialQueue userQueue;
    private readonly OwnerLoop<Event> loop;
    private readonly IServerStatus<TState, TEvent>? status;

    // Owned by the loop.
    private readonly List<ServerGoal<TState, TEvent>> goals = new();
    private readonly Dictionary<string, ServerGoal<TState, TEvent>> goalsById = new(StringComparer.Ordinal);
    private readonly LinkedList<ServerGoal<TState, TEvent>> waiting = new();
    private ServerGoal<TState, TEvent>? current;
    private long lastCancel;
    private bool accepting = true;
    private bool stopped;
    private int live;

    public ServerCore(
        string name,
        ServerDialect<TState, TEvent> dialect,
        ServerPolicy policy,
        ServerHandlers<TState, TEvent> handlers,
        IServerWire<TState, TEvent> wire,
        LogSink log,
        TimeProvider? time = null,
        IServerStatus<TState, TEvent>? status = null)
    {
        Name = name;
        this.dialect = dialect;
        Policy = policy;
        this.handlers = handlers;
        this.wire = wire;
        this.log = log;
        this.time = time ?? TimeProvider.System;
        this.status = status;
        userQueue = new SerialQueue(log, $"action server {name}");
        loop = new OwnerLoop<Event>(HandleAsync, (e, x) => log.Error($"{Name}: the server could not handle {e.GetType().Name}.", x));
        status?.Attach(this);
    }

    public string Name { get; }

    public ServerPolicy Policy { get; }

    public ServerDialect<TState, TEvent> Dialect => dialect;

    public TimeProvider Time => time;

    /// <summary>Goals received and not yet ended (a snapshot).</summary>
    public int ActiveGoals => Volatile.Read(ref live);

    /// <summary>Ends once the server stopped and every event before the stop was handled.</summary>
    public Task Completion => loop.Completion;

    /// <inheritdoc />
    IReadOnlyList<ServerGoal<TState, TEvent>> IServerStatusHost<TState, TEvent>.Goals => goals;

    /// <summary>Starts the dialect's status publication, if it has one.</summary>
    public void Start() => loop.Post(new StartTimers());

    /// <summary>A goal from the wire. <paramref name="duplicate"/> runs (on the user queue) if its id is already tracked.</summary>
    public void Arrive(ServerGoal<TState, TEvent> goal, Action duplicate) => loop.Post(new Arrived(goal, duplicate));

    /// <summary>A cancel from the wire: by id, by stamp (every goal stamped at or before it), or all (empty id, zero stamp).</summary>
    public void Cancel(string id, long stamp) => loop.Post(new CancelArrived(id ?? "", stamp));

    /// <summary>
    /// A decision on a goal: <paramref name="choose"/> picks, from the state the goal is in when the
    /// loop gets to it, the events to apply (or <c>null</c> for none); the task says what happened.
    /// A step the table refuses changes nothing and publishes nothing.
    /// </summary>
    public Task<Decision> DecideAsync(ServerGoal<TState, TEvent> goal, Func<TState, Step?> choose, object? result)
    {
        var reply = new TaskCompletionSource<Decision>(TaskCreationOptions.RunContinuationsAsynchronously);
        if (!loop.Post(new Decide(goal, choose, result, reply)))
        {
            TState state = goal.State;
            reply.TrySetResult(new Decision(false, state, state, default));
        }

        return reply.Task;
    }

    /// <summary>
    /// The same decision, awaited under <paramref name="cancellationToken"/>: a cancel stops the
    /// wait (with <see cref="OperationCanceledException"/>), not the decision, which the loop still
    /// makes. On a stopped server it completes at once, refused, as the overload without a token does.
    /// </summary>
    public Task<Decision> DecideAsync(ServerGoal<TState, TEvent> goal, Func<TState, Step?> choose, object? result, CancellationToken cancellationToken)
    {
        Task<Decision> decided = DecideAsync(goal, choose, result);
        return decided.IsCompleted || !cancellationToken.CanBeCanceled ? decided : AwaitUnder(decided, cancellationToken);

        static async Task<Decision> AwaitUnder(Task<Decision> decided, CancellationToken cancellationToken)
        {
            await Waits.WaitAsync(decided, cancellationToken).ConfigureAwait(false);
            return await decided.ConfigureAwait(false);
        }
    }

    /// <summary>Applies one event, as the overload with a chooser does.</summary>
    public Task<Decision> DecideAsync(ServerGoal<TState, TEvent> goal, TEvent trigger, string? text, object? result) =>
        DecideAsync(goal, _ => new Step(new[] { trigger }, text), result);

    /// <summary>
    /// Feedback of a goal: published, in order with the goal's transitions, if the goal takes
    /// feedback when the loop gets to it (so none follows a result); <c>false</c> once the server
    /// has stopped. <paramref name="feedback"/> must not change after: it is serialized on the loop.
    /// </summary>
    public bool Feedback(ServerGoal<TState, TEvent> goal, object feedback) => loop.Post(new FeedbackArrived(goal, feedback));

    /// <summary>Publishes the dialect's status now, if it has one.</summary>
    public void PublishStatus() => loop.Post(new StatusNow());

    /// <summary>The connection was lost: every goal under way ends (<see cref="ServerDialect{TState, TEvent}.EndOnDrop"/>), its token fired; the server goes on taking goals.</summary>
    public void ConnectionLost(string reason) => loop.Post(new Lost(reason));

    /// <summary>The connection is back: the dialect's status goes out at once, so clients see the goals ended by the drop.</summary>
    public void Reconnected() => loop.Post(new StatusNow());

    /// <summary>The socket is gone for good: the timers stop.</summary>
    public void StopTimers() => loop.Post(new Quiet());

    /// <summary>Stops taking goals, ends every goal under way with <paramref name="reason"/>, publishes the last status (if the dialect has one) and ends the loop.</summary>
    public Task StopAsync(string reason)
    {
        var reply = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        return loop.Post(new Stop(reason, reply)) ? reply.Task : Task.CompletedTask;
    }

    /// <summary>Completes when every event posted before it was handled (tests step the core with it).</summary>
    public Task WhenIdleAsync() => loop.WhenIdleAsync();

    /// <summary>Writes a log line off the loop (the log may be the user's delegate).</summary>
    public void Log(Action<LogSink> write) => userQueue.Post(() => write(log));

    /// <inheritdoc />
    bool IServerStatusHost<TState, TEvent>.Post(Action onLoop) => loop.Post(new OnLoop(onLoop));

    /// <inheritdoc />
    void IServerStatusHost<TState, TEvent>.Forget(Predicate<ServerGoal<TState, TEvent>> expired) =>
        goals.RemoveAll(goal =>
        {
            if (!expired(goal))
            {
                return false;
            }

            goalsById.Remove(goal.Id);
            return true;
        });

    private ValueTask HandleAsync(Event e)
    {
        switch (e)
        {
            case Arrived a:
                OnArrived(a.Goal, a.Duplicate);
                break;
            case Admitted a:
                OnAdmitted(a.Goal, a.Refusal, a.AtHandOver);
                break;
            case CancelArrived c:
                OnCancel(c.Id, c.Stamp);
                break;
            case Decide d:
                OnDecide(d);
                break;
            case CancelHanded c:
                c.Reply.TrySetResult(RequestCancelNow(c.Goal, notify: false));
                break;
            case FeedbackArrived f:
                TState state = f.Goal.State;
                if (dialect.TakesFeedback(state))
                {
                    wire.PublishFeedback(f.Goal, state, f.Feedback);
                }

                break;
            case OnLoop run:
                run.Run();
                break;
            case StatusNow:
                status?.PublishNow();
                break;
            case Lost l:
                OnLost(l.Reason);
                break;
            case StartTimers:
                if (!stopped)
                {
                    status?.Start();
                }

                break;
            case Quiet:
                status?.Quiet();
                break;
            case Stop s:
                OnStop(s.Reason);
                s.Reply.TrySetResult(true);
                break;
        }

        return default;
    }

    private void OnArrived(ServerGoal<TState, TEvent> goal, Action duplicate)
    {
        if (!accepting)
        {
            return;
        }

        if (goalsById.ContainsKey(goal.Id))
        {
            userQueue.Post(duplicate);
            return;
        }

        goals.Add(goal);
        goalsById.Add(goal.Id, goal);
        live++;
        Volatile.Write(ref live, live);
        if (status is not null && status.TakeCancelFor(goal.Id))
        {
            Apply(goal, new[] { dialect.Canceled }, "canceled before it arrived", null, notify: false);
            return;
        }

        if (goal.Stamp != 0 && lastCancel != 0 && goal.Stamp <= lastCancel)
        {
            Apply(goal, new[] { dialect.Canceled }, "canceled on arrival: it is stamped at or before the last cancel request", null, notify: false);
            return;
        }

        if (handlers.Admit is not null && !handlers.AdmitAtHandOver)
        {
            AdmitLater(goal, atHandOver: false);
            return;
        }

        Receive(goal);
    }

    private void AdmitLater(ServerGoal<TState, TEvent> goal, bool atHandOver)
    {
        Func<ServerGoal<TState, TEvent>, string?> admit = handlers.Admit!;
        userQueue.Post(() =>
        {
            string? refusal;
            try
            {
                refusal = admit(goal);
            }
#pragma warning disable CA1031 // A validator that throws rejects the goal; the client must hear of it.
            catch (Exception e)
#pragma warning restore CA1031
            {
                refusal = "the goal could not be validated: " + e.Message;
            }

            // Written before the rejection is published, so whoever hears the end can read why.
            if (refusal is not null)
            {
                log.Info($"Rejected goal {goal.Id} of {Name}: {refusal}");
            }

            loop.Post(new Admitted(goal, refusal, atHandOver));
        });
    }

    private void OnAdmitted(ServerGoal<TState, TEvent> goal, string? refusal, bool atHandOver)
    {
        if (dialect.IsTerminal(goal.State))
        {
            return;
        }

        if (refusal is not null)
        {
            Apply(goal, new[] { dialect.Reject }, refusal, null, notify: false);
            return;
        }

        if (atHandOver)
        {
            StartExecute(goal);
        }
        else if (accepting)
        {
            Receive(goal);
        }
    }

    /// <summary>The policy's rule for a goal taken into the table.</summary>
    private void Receive(ServerGoal<TState, TEvent> goal)
    {
        switch (Policy)
        {
            case ServerPolicy.Queued:
                if (current is null)
                {
                    current = goal;
                    HandOver(goal);
                }
                else
                {
                    waiting.AddLast(goal);
                }

                break;
            case ServerPolicy.Simple:
                ReceiveSimple(goal);
                break;
            default:
                HandOver(goal);
                break;
        }
    }

    /// <summary>SimpleActionServer's rule: a new goal replaces the waiting one and preempts the current one; an older one is canceled.</summary>
    private void ReceiveSimple(ServerGoal<TState, TEvent> goal)
    {
        bool currentLive = current is not null && !dialect.IsTerminal(current.State);
        ServerGoal<TState, TEvent>? replaced = waiting.First?.Value;
        if ((currentLive && goal.Stamp < current!.Stamp) || (replaced is not null && goal.Stamp < replaced.Stamp))
        {
            Apply(goal, new[] { dialect.Canceled }, "canceled: a goal stamped later was already received", null, notify: false);
            return;
        }

        if (replaced is not null)
        {
            waiting.Clear();
            Apply(replaced, new[] { dialect.Canceled }, "canceled: replaced by a newer goal", null, notify: false);
        }

        if (currentLive)
        {
            waiting.AddLast(goal);
            RequestCancel(current!);
        }
        else
        {
            current = goal;
            HandOver(goal);
        }
    }

    /// <summary>Gives a goal whose turn has come to the user: the hand-driven hook on the user queue, or its execute delegate.</summary>
    private void HandOver(ServerGoal<TState, TEvent> goal)
    {
        goal.HandedOver = true;
        if (handlers.HandOver is { } hook)
        {
            userQueue.Post(() =>
            {
                // Canceled before anyone saw it (a ROS 2 cancel waits for an accept): it ends canceled, unseen.
                if (goal.CancelPending)
                {
                    _ = DecideAsync(goal, s => EqualityComparer<TState>.Default.Equals(s, dialect.Initial) ? new Step(dialect.CancelUnhanded, "canceled before it started") : null, null);
                    return;
                }

                hook(goal);
            });
            return;
        }

        if (goal.IsCancelRequested)
        {
            Apply(goal, dialect.CancelUnhanded, "canceled before it started", null, notify: false);
            return;
        }

        if (handlers.Admit is not null && handlers.AdmitAtHandOver)
        {
            AdmitLater(goal, atHandOver: true);
            return;
        }

        StartExecute(goal);
    }

    private void StartExecute(ServerGoal<TState, TEvent> goal)
    {
        if (!Apply(goal, dialect.Start, "", null, notify: false).Applied)
        {
            return;
        }

        ApplyPendingCancel(goal);
        Func<ServerGoal<TState, TEvent>, Task<object?>> execute = handlers.Execute!;
        _ = Task.Run(() => GoalExecution.RunAsync(
            () => execute(goal),
            () => goal.IsCancelRequested,
            result => DecideAsync(goal, ReturnedStep(goal), result),
            () => DecideAsync(goal, CanceledStep, null),
            e =>
            {
                Log(l => l.Error($"Goal {goal.Id} of {Name} failed.", e));
                _ = DecideAsync(goal, _ => new Step(new[] { dialect.Abort }, e.Message), null);
            }));
    }

    // A returned result succeeds the goal, or, after a cancel, cancels it with the result as the partial one.
    private Func<TState, Step?> ReturnedStep(ServerGoal<TState, TEvent> goal) =>
        _ => goal.IsCancelRequested && goal.Machine.Allows(dialect.Canceled)
            ? new Step(new[] { dialect.Canceled }, "canceled")
            : new Step(new[] { dialect.Succeed }, "");

    // A handler that stopped on its token: canceled where the table allows it, else ended as on a drop.
    private Step? CanceledStep(TState state) =>
        dialect.Table.ContainsKey((state, dialect.Canceled)) ? new Step(new[] { dialect.Canceled }, "canceled")
        : dialect.IsTerminal(state) ? null
        : new Step(dialect.EndOnDrop(state), "the goal was stopped");

    private void OnDecide(Decide d)
    {
        Step? step = d.Choose(d.Goal.State);
        Decision decision = step is { } s
            ? Apply(d.Goal, s.Events, s.Text, d.Result, notify: false)
            : new Decision(false, d.Goal.State, d.Goal.State, default);
        if (decision.Applied)
        {
            ApplyPendingCancel(d.Goal);
        }

        d.Reply.TrySetResult(decision);
    }

    /// <summary>A cancel that came while the table had no edge for it (ROS 2, before the accept) applies once it has.</summary>
    private void ApplyPendingCancel(ServerGoal<TState, TEvent> goal)
    {
        if (goal.CancelPending && !dialect.IsTerminal(goal.State) && goal.Machine.Allows(dialect.CancelRequest))
        {
            goal.CancelPending = false;
            Apply(goal, new[] { dialect.CancelRequest }, null, null, notify: true);
        }
    }

    /// <summary>
    /// A cancel from outside (a client, a newer goal). A goal a hand-driven face holds is asked on
    /// the user queue, behind the hooks already queued: the face sees its hand-over (and decides
    /// on it) before the cancel, as it would if the cancel came a moment later.
    /// </summary>
    private void RequestCancel(ServerGoal<TState, TEvent> goal)
    {
        if (dialect.IsTerminal(goal.State))
        {
            return;
        }

        if (handlers.HandOver is not null && goal.HandedOver)
        {
            Action<ServerGoal<TState, TEvent>, TState>? hook = handlers.CancelRequested;
            userQueue.Post(() =>
            {
                // Not waited for on the queue: that would hold a pool thread until the loop, which
                // runs on the pool too, decides. The hook is queued once it has decided.
                var reply = new TaskCompletionSource<Decision>(TaskCreationOptions.RunContinuationsAsynchronously);
                if (loop.Post(new CancelHanded(goal, reply)) && hook is not null)
                {
                    _ = reply.Task.ContinueWith(
                        decided =>
                        {
                            Decision decision = decided.Result;
                            if (decision.Applied)
                            {
                                userQueue.Post(() => hook(goal, decision.Reached));
                            }
                        },
                        CancellationToken.None,
                        TaskContinuationOptions.OnlyOnRanToCompletion | TaskContinuationOptions.ExecuteSynchronously,
                        TaskScheduler.Default);
                }
            });
            return;
        }

        RequestCancelNow(goal, notify: true);
    }

    /// <summary>Applies a cancel request where the table has an edge for it, else keeps it for when it has.</summary>
    private Decision RequestCancelNow(ServerGoal<TState, TEvent> goal, bool notify)
    {
        TState state = goal.State;
        if (dialect.IsTerminal(state))
        {
            return new Decision(false, state, state, dialect.CancelRequest);
        }

        if (goal.Machine.Allows(dialect.CancelRequest))
        {
            return Apply(goal, new[] { dialect.CancelRequest }, null, null, notify);
        }

        // Only a goal not yet taken on can have no edge for a cancel and still need one later
        // (ROS 2 before the accept); one already canceling has its cancel.
        if (EqualityComparer<TState>.Default.Equals(state, dialect.Initial))
        {
            goal.CancelPending = true;
            goal.MarkCancelRequested();
        }

        return new Decision(false, state, state, dialect.CancelRequest);
    }

    private void OnCancel(string id, long stamp)
    {
        if (!accepting)
        {
            return;
        }

        bool all = id.Length == 0 && stamp == 0;
        ServerGoal<TState, TEvent>[] matches = goals
            .Where(g => !dialect.IsTerminal(g.State) && (all || g.Id == id || (stamp != 0 && g.Stamp <= stamp)))
            .ToArray();
        foreach (ServerGoal<TState, TEvent> goal in matches)
        {
            // A goal still waiting for its turn was never the user's: it ends here, without a hook.
            if (waiting.Remove(goal))
            {
                Apply(goal, dialect.CancelUnhanded, "canceled before it started", null, notify: false);
            }
            else
            {
                RequestCancel(goal);
            }
        }

        if (id.Length > 0 && !goalsById.ContainsKey(id) && (status is null || !status.KeepCancel(id, stamp)))
        {
            Log(l => l.Debug($"Ignored a cancel for goal {id} of {Name}, which is not under way."));
        }

        if (stamp > lastCancel)
        {
            lastCancel = stamp;
        }

        RequestStatus();
    }

    /// <summary>
    /// Applies <paramref name="events"/> in order, stopping at the first the table refuses. Each
    /// applied one may publish: a cancel request fires the goal's token (and the hand-driven hook
    /// if <paramref name="notify"/>), a terminal one publishes the result, then the status array.
    /// </summary>
    private Decision Apply(ServerGoal<TState, TEvent> goal, IReadOnlyList<TEvent> events, string? text, object? result, bool notify)
    {
        TState start = goal.State;
        TEvent last = default;
        foreach (TEvent trigger in events)
        {
            last = trigger;
            if (!goal.Machine.TryFire(trigger, out TState from, out TState to))
            {
                return new Decision(false, start, from, trigger);
            }

            if (text is not null)
            {
                goal.Text = text;
            }

            if (Events.Equals(trigger, dialect.CancelRequest))
            {
                goal.MarkCancelRequested();
                goal.FireToken();
                if (notify && goal.HandedOver && handlers.CancelRequested is { } hook)
                {
                    userQueue.Post(() => hook(goal, to));
                }
            }

            if (dialect.IsTerminal(to))
            {
                Ended(goal, to, result);
            }
            else
            {
                RequestStatus();
            }
        }

        return new Decision(true, start, goal.State, last);
    }

    private void Ended(ServerGoal<TState, TEvent> goal, TState terminal, object? result)
    {
        goal.EndedAt = time.GetTimestamp();
        goal.CancelPending = false;
        Volatile.Write(ref live, live - 1);
        waiting.Remove(goal);
        wire.PublishResult(goal, terminal, result);
        RequestStatus();
        if (status is null || !status.KeepsEnded)
        {
            Forget(goal);
        }

        goal.Complete(terminal);
        if (goal == current)
        {
            current = null;
            if (accepting)
            {
                PromoteNext();
            }
        }
    }

    private void Forget(ServerGoal<TState, TEvent> goal)
    {
        goals.Remove(goal);
        goalsById.Remove(goal.Id);
    }

    private void PromoteNext()
    {
        while (waiting.First is { } first)
        {
            waiting.RemoveFirst();
            if (!dialect.IsTerminal(first.Value.State))
            {
                current = first.Value;
                HandOver(first.Value);
                return;
            }
        }
    }

    private void OnLost(string reason)
    {
        if (!accepting)
        {
            return;
        }

        // The waiting line goes first, so no goal is handed over while the others end.
        waiting.Clear();
        current = null;
        EndAll(reason);
    }

    private void EndAll(string reason)
    {
        foreach (ServerGoal<TState, TEvent> goal in goals.Where(g => !dialect.IsTerminal(g.State)).ToArray())
        {
            // Counted as a cancel request, so a handler that stops by throwing on its token is no failure.
            goal.MarkCancelRequested();
            Apply(goal, dialect.EndOnDrop(goal.State), reason, null, notify: false);
            goal.FireToken();
        }
    }

    private void OnStop(string reason)
    {
        if (stopped)
        {
            return;
        }

        accepting = false;
        waiting.Clear();
        current = null;
        EndAll(reason);
        status?.Stopped();
        stopped = true;
        loop.Complete();
    }

    /// <summary>Tells the dialect's status of a change, while the server takes goals (a stop publishes once, at its end).</summary>
    private void RequestStatus()
    {
        if (accepting)
        {
            status?.Changed();
        }
    }

    /// <summary>Events in the loop's charge to apply, and the text their transitions carry (<c>null</c>: unchanged).</summary>
    internal readonly record struct Step(IReadOnlyList<TEvent> Events, string? Text);

    /// <summary>
    /// What a decision did: whether every step was applied, the state it started from, the state
    /// reached (where it stands if refused), and the event applied last or refused.
    /// </summary>
    internal readonly record struct Decision(bool Applied, TState From, TState Reached, TEvent Trigger);

    private abstract record Event;

    private sealed record Arrived(ServerGoal<TState, TEvent> Goal, Action Duplicate) : Event;

    private sealed record Admitted(ServerGoal<TState, TEvent> Goal, string? Refusal, bool AtHandOver) : Event;

    private sealed record CancelArrived(string Id, long Stamp) : Event;

    private sealed record Decide(ServerGoal<TState, TEvent> Goal, Func<TState, Step?> Choose, object? Result, TaskCompletionSource<Decision> Reply) : Event;

    private sealed record CancelHanded(ServerGoal<TState, TEvent> Goal, TaskCompletionSource<Decision> Reply) : Event;

    private sealed record FeedbackArrived(ServerGoal<TState, TEvent> Goal, object Feedback) : Event;

    private sealed record OnLoop(Action Run) : Event;

    private sealed record StatusNow : Event;

    private sealed record Lost(string Reason) : Event;

    private sealed record StartTimers : Event;

    private sealed record Quiet : Event;

    private sealed record Stop(string Reason, TaskCompletionSource<bool> Reply) : Event;
}

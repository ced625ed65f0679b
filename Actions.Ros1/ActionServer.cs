namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.Std;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// An actionlib (ROS 1) action server over rosbridge topics, following actionlib's rules: an
/// empty goal id gets one from the server, a zero stamp becomes now, a duplicate id is ignored; a
/// cancel with an empty id and a zero stamp cancels every goal, one with an id cancels that goal
/// (even if it arrives before the goal), and one with a stamp cancels every goal stamped at or
/// before it, including goals that arrive later. The status array lists every goal with its id,
/// stamp, status and text, every <see cref="ActionServerOptions.StatusPeriod"/> and on change, at
/// most once per 50 ms (a burst of changes is folded into one array, read when it is published, so
/// it never shows a goal older than an array or result before it); ended goals stay listed for
/// <see cref="ActionServerOptions.StatusRetention"/>.
/// </summary>
/// <remarks>
/// Each goal runs the execute delegate on the thread pool, in its own
/// <see cref="GoalContext{TGoal, TFeedback, TResult}"/>, and its outcome ends the goal: returning
/// a result succeeds it — or, if a cancel was asked for meanwhile, preempts it with that result as
/// the partial one; throwing <see cref="OperationCanceledException"/> after a cancel preempts it;
/// any other exception aborts it with the exception's message. A goal canceled before its
/// delegate starts ends recalled without it. A goal already ended through the context keeps its end.
/// When the socket's connection is lost (with reconnect on), every goal under way ends, as on a
/// ROS 2 server: aborted if taken on, rejected if not, its token fired; the server goes on taking
/// goals on the new connection.
/// </remarks>
/// <typeparam name="TGoal">The goal message type (<c>pkg/FooGoal</c>).</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class ActionServer<TGoal, TFeedback, TResult> : IAsyncDisposable
    where TGoal : Message, new()
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    // Cancels for goals not seen yet: goal and cancel travel on different topics, so a client's
    // cancel may be handled before its goal. Bounded, because ids that never come would pile up.
    private const int RememberedCancelLimit = 1024;

    // The shortest time between two status arrays published on change (see StatusCoalescer).
    internal static readonly TimeSpan StatusCoalescing = TimeSpan.FromMilliseconds(50);

    private static readonly GoalIds Ids = new();
    private readonly RosSocket socket;
    private readonly ActionlibTopics topics;
    private readonly SerialQueue events;
    private readonly StatusCoalescer statusOnChange;
    private readonly Func<GoalContext<TGoal, TFeedback, TResult>, Task<TResult>>? execute;
    private readonly Func<TGoal, string?>? validate;
    private readonly Action<GoalContext<TGoal, TFeedback, TResult>>? onGoal;
    private readonly Action<GoalContext<TGoal, TFeedback, TResult>, ActionStatus>? onCancelRequested;

    // Guards the goal list, remembered cancels and the policy's slots; never held while calling
    // user code or while taking a goal's own gate.
    private readonly object gate = new();
    private readonly List<Tracked> goals = new();
    private readonly Dictionary<string, Tracked> goalsById = new(StringComparer.Ordinal);
    private readonly Dictionary<string, RememberedCancel> remembered = new(StringComparer.Ordinal);
    private readonly Queue<string> rememberedOrder = new();

    // Serializes status publication, so arrays leave in the order their snapshots were taken, and
    // orders feedback and results with them: an array read before a goal's result or feedback
    // never leaves after it (roslibjs takes each status it hears as the goal's latest).
    private readonly object statusGate = new();
    private Time lastCancel = RosTime.Zero();
    private GoalContext<TGoal, TFeedback, TResult>? current;
    private GoalContext<TGoal, TFeedback, TResult>? waiting;
    private bool accepting;
    private int started;
    private long seq;
    private Timer? timer;
    private string? statusPublication;
    private string? feedbackPublication;
    private string? resultPublication;
    private string? goalSubscription;
    private string? cancelSubscription;

    /// <summary>A server of <paramref name="actionName"/> that runs <paramref name="execute"/> for each goal it takes on.</summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action, for example <c>/fibonacci</c>.</param>
    /// <param name="execute">Does the work of one goal; see the remarks for how its outcome ends the goal.</param>
    /// <param name="options">Policy, status timing and type; <see cref="ActionServerOptions.Default"/> unless given.</param>
    /// <param name="validate">
    /// Returns <c>null</c> to accept a goal, or why it is rejected (the client sees
    /// <see cref="ActionStatus.REJECTED"/> with that text). It runs as each goal arrives, off the
    /// socket's receive loop; a rejected goal preempts nothing.
    /// </param>
    public ActionServer(
        RosSocket socket,
        string actionName,
        Func<GoalContext<TGoal, TFeedback, TResult>, Task<TResult>> execute,
        ActionServerOptions? options = null,
        Func<TGoal, string?>? validate = null)
        : this(socket, actionName, options ?? ActionServerOptions.Default, socket?.LogSink)
    {
        this.execute = execute ?? throw new ArgumentNullException(nameof(execute));
        this.validate = validate;
    }

    /// <summary>
    /// A server whose goals are driven by hand: <paramref name="onGoal"/> sees each goal handed
    /// over and <paramref name="onCancelRequested"/> each cancel of one (with the state it led to), in order, on the server's
    /// queue. The reference API's adapter decides each step from there.
    /// </summary>
    internal ActionServer(
        RosSocket socket,
        string actionName,
        ActionServerOptions options,
        LogSink? log,
        Action<GoalContext<TGoal, TFeedback, TResult>> onGoal,
        Action<GoalContext<TGoal, TFeedback, TResult>, ActionStatus> onCancelRequested)
        : this(socket, actionName, options, log)
    {
        this.onGoal = onGoal;
        this.onCancelRequested = onCancelRequested;
    }

    private ActionServer(RosSocket socket, string actionName, ActionServerOptions options, LogSink? log)
    {
        this.socket = socket ?? throw new ArgumentNullException(nameof(socket));
        Options = options ?? throw new ArgumentNullException(nameof(options));
        options.Validate();
        topics = ActionlibTopics.For<TGoal>(actionName, options.ActionType);
        Log = log ?? socket.LogSink;
        events = new SerialQueue(Log, $"action server {topics.ActionName}");
        statusOnChange = new StatusCoalescer(
            PublishStatus,
            StatusCoalescing,
            interval => StatusDelay(interval),
            e => Log.Error($"{ActionName}: the status could not be published.", e));
    }

    /// <summary>The action's name.</summary>
    public string ActionName => topics.ActionName;

    /// <summary>The actionlib action type, <c>pkg/FooAction</c>.</summary>
    public string ActionType => topics.ActionType;

    /// <summary>How this server behaves.</summary>
    public ActionServerOptions Options { get; }

    /// <summary>Goals received and not yet ended.</summary>
    public int ActiveGoals
    {
        get
        {
            lock (gate)
            {
                return goals.Count(g => !GoalTransitions.IsTerminal(g.Context.Status));
            }
        }
    }

    internal LogSink Log { get; }

    /// <summary>How the status coalescing waits out its interval; a test sets its own to step time by hand.</summary>
    internal Func<TimeSpan, Task> StatusDelay { get; set; } = interval => Task.Delay(interval);

    /// <summary>Held while a goal publishes feedback (before its own gate) and while a result goes out with the status after it.</summary>
    internal object PublicationGate => statusGate;

    /// <summary>Advertises the status, feedback and result topics and subscribes to goals and cancels; goals arrive from then on.</summary>
    /// <exception cref="RosConnectionException">The socket is closed.</exception>
    public void Start()
    {
        if (Interlocked.Exchange(ref started, 1) != 0)
        {
            return;
        }

        try
        {
            // No queue_size: rosbridge's default publisher queue (100) keeps a burst of results;
            // a small one drops them, and a lost result leaves its client waiting.
            statusPublication = socket.Advertise(topics.Status, ActionlibTopics.StatusType);
            feedbackPublication = socket.Advertise(topics.Feedback, topics.FeedbackType);
            resultPublication = socket.Advertise(topics.Result, topics.ResultType);
        }
        catch (RosConnectionException)
        {
            // Nothing went out on a closed socket: a later Start may try again.
            Interlocked.Exchange(ref started, 0);
            throw;
        }

        lock (gate)
        {
            accepting = true;
        }

        // Both handlers run on the one server queue: goals and cancels are decided one at a time,
        // in the order they arrived on the connection, and never on the socket's receive loop.
        goalSubscription = socket.Subscribe<WireGoal<TGoal>>(topics.Goal, topics.GoalType, OnGoal, queue_length: 0, queue: events);
        cancelSubscription = socket.Subscribe<GoalID>(topics.Cancel, ActionlibTopics.CancelType, OnCancel, queue_length: 0, queue: events);
        socket.ConnectionLost += OnConnectionLost;
        timer = new Timer(static s => ((ActionServer<TGoal, TFeedback, TResult>)s!).OnTick(), this, TimeSpan.Zero, Options.StatusPeriod);
        _ = socket.Completion.ContinueWith(
            _ => timer.Dispose(),
            CancellationToken.None,
            TaskContinuationOptions.ExecuteSynchronously,
            TaskScheduler.Default);
    }

    /// <summary>
    /// Stops taking goals, ends every goal still under way (rejected if it was never taken on,
    /// aborted if it was, with the reason that the server stopped), publishes the last status and
    /// withdraws the topics.
    /// </summary>
    public Task StopAsync()
    {
        Stop();
        return Task.CompletedTask;
    }

    /// <inheritdoc />
    public ValueTask DisposeAsync()
    {
        Stop();
        return default;
    }

    /// <summary>Publishes the status array now: every goal tracked, with its id, stamp, status and text.</summary>
    public void PublishStatus()
    {
        lock (statusGate)
        {
            // A status is stale by the next tick: while reconnecting, queuing it would only crowd
            // out results and feedback, which must not be lost.
            if (statusPublication is null || socket.State == RosSocketState.Reconnecting)
            {
                return;
            }

            var array = new GoalStatusArray { header = NextHeader(), status_list = SnapshotStatuses() };
            // Never waits for room: the next array supersedes this one, and the status gate is held.
            TryPublish(statusPublication, array, "the status", wait: TimeSpan.Zero);
        }
    }

    private void Stop()
    {
        if (Interlocked.Exchange(ref started, 0) != 1)
        {
            return;
        }

        GoalContext<TGoal, TFeedback, TResult>[] live;
        lock (gate)
        {
            accepting = false;
            live = goals.Select(g => g.Context).ToArray();
        }

        socket.ConnectionLost -= OnConnectionLost;
        timer?.Dispose();
        ActionlibTopics.Withdraw(socket, new[] { goalSubscription, cancelSubscription }, Array.Empty<string?>());

        foreach (GoalContext<TGoal, TFeedback, TResult> goal in live)
        {
            goal.End("the action server stopped");
        }

        string? status;
        lock (statusGate)
        {
            PublishStatus();
            status = statusPublication;
            statusPublication = null;
        }

        ActionlibTopics.Withdraw(socket, Array.Empty<string?>(), new[] { status, feedbackPublication, resultPublication });
    }

    // Exempt from the publish bound: a result must not be dropped; status and feedback are superseded by the next one.
    internal void PublishResult(GoalStatus status, TResult result) =>
        TryPublish(resultPublication, new WireResult<TResult> { header = NextHeader(), status = status, result = result }, $"the result of goal {status.goal_id.id}", exempt: true);

    internal void PublishFeedback(GoalStatus status, TFeedback feedback) =>
        TryPublish(feedbackPublication, new WireFeedback<TFeedback> { header = NextHeader(), status = status, feedback = feedback }, $"feedback of goal {status.goal_id.id}");

    /// <summary>
    /// Called by a goal after each of its transitions, outside its gate; a terminal one brings the
    /// status its result carries (<paramref name="ending"/>), published here before the status array.
    /// </summary>
    internal void OnGoalChanged(GoalContext<TGoal, TFeedback, TResult> goal, ActionStatus status, GoalStatus? ending, TResult? result)
    {
        if (GoalTransitions.IsTerminal(status))
        {
            bool promote;
            lock (gate)
            {
                if (goalsById.TryGetValue(goal.Id, out Tracked? entry))
                {
                    entry.EndedAt = Stopwatch.GetTimestamp();
                }

                if (waiting == goal)
                {
                    waiting = null;
                }

                promote = goal == current && waiting is not null;
            }

            if (promote)
            {
                // The next goal is handed over from the server's queue, like every goal.
                events.Post(PromoteWaiting);
            }
        }

        lock (statusGate)
        {
            if (ending is not null)
            {
                PublishResult(ending, result ?? new TResult());
            }

            statusOnChange.Request();
        }
    }

    private void OnGoal(WireGoal<TGoal> message)
    {
        GoalID requested = message.goal_id ?? new GoalID();
        string id = string.IsNullOrEmpty(requested.id) ? Ids.Next(DateTime.UtcNow) : requested.id;
        Time stamp = RosTime.IsZero(requested.stamp) ? RosTime.Now() : RosTime.Copy(requested.stamp);
        var goal = new GoalContext<TGoal, TFeedback, TResult>(this, id, stamp, message.goal ?? new TGoal());
        string? cancelText = null;
        bool duplicate;
        lock (gate)
        {
            if (!accepting)
            {
                return;
            }

            duplicate = goalsById.ContainsKey(id);
            if (!duplicate)
            {
                var entry = new Tracked(goal);
                goals.Add(entry);
                goalsById.Add(id, entry);
                if (remembered.Remove(id))
                {
                    cancelText = "canceled before it arrived";
                }
                else if (!RosTime.IsZero(requested.stamp) && !RosTime.IsZero(lastCancel) && RosTime.Compare(requested.stamp, lastCancel) <= 0)
                {
                    cancelText = "canceled on arrival: it is stamped at or before the last cancel request";
                }
            }
        }

        if (duplicate)
        {
            Log.Debug($"Ignored goal {id} of {ActionName}: a goal with that id is already tracked.");
            return;
        }

        if (cancelText is not null)
        {
            goal.Fire(GoalEvent.Canceled, cancelText, null);
            return;
        }

        if (execute is not null && !Validate(goal))
        {
            return;
        }

        if (Options.Policy == GoalPolicy.Concurrent)
        {
            Hand(goal);
            return;
        }

        ReceiveOneAtATime(goal);
    }

    /// <summary>
    /// A broken connection ends every goal under way, as the ROS 2 server's do (where the bridge
    /// aborts them at their clients): aborted if taken on, rejected if not, each handler's token
    /// firing. Unlike ROS 2 nobody ends them for us, and a handler that ran on would publish
    /// feedback and a result into a connection that no longer reaches its client. The result goes
    /// out on the next connection, and the status array lists the end for as long as
    /// <see cref="ActionServerOptions.StatusRetention"/>, so an actionlib client that is still
    /// waiting sees ABORTED with the reason once the server is back, not a goal that vanished.
    /// </summary>
    private void OnConnectionLost(object? sender, RosConnectionException lost) =>
        // On the server's queue: goals that arrived before the break are decided first, and none
        // is handed over while the others end.
        events.Post(EndGoalsOfALostConnection);

    private void EndGoalsOfALostConnection()
    {
        GoalContext<TGoal, TFeedback, TResult>[] live;
        lock (gate)
        {
            if (!accepting)
            {
                return;
            }

            // Ended with the rest rather than promoted when the current goal ends.
            waiting = null;
            live = goals.Select(g => g.Context).Where(g => !GoalTransitions.IsTerminal(g.Status)).ToArray();
        }

        foreach (GoalContext<TGoal, TFeedback, TResult> goal in live)
        {
            goal.End("the connection to rosbridge was lost");
        }
    }

    private bool Validate(GoalContext<TGoal, TFeedback, TResult> goal)
    {
        string? refusal;
        try
        {
            refusal = validate?.Invoke(goal.Goal);
        }
#pragma warning disable CA1031 // A validator that throws rejects the goal; the client must hear of it.
        catch (Exception e)
#pragma warning restore CA1031
        {
            refusal = "the goal could not be validated: " + e.Message;
        }

        if (refusal is null)
        {
            return true;
        }

        Log.Info($"Rejected goal {goal.Id} of {ActionName}: {refusal}");
        goal.SetRejected(refusal);
        return false;
    }

    /// <summary>SimpleActionServer's rule for a new goal: it replaces the waiting one and preempts the current one.</summary>
    private void ReceiveOneAtATime(GoalContext<TGoal, TFeedback, TResult> goal)
    {
        GoalContext<TGoal, TFeedback, TResult>? replaced = null;
        GoalContext<TGoal, TFeedback, TResult>? preempted = null;
        bool stale;
        bool handNow = false;
        lock (gate)
        {
            bool currentLive = current is not null && !GoalTransitions.IsTerminal(current.Status);
            stale = (currentLive && RosTime.Compare(goal.Stamp, current!.Stamp) < 0)
                || (waiting is not null && RosTime.Compare(goal.Stamp, waiting.Stamp) < 0);
            if (!stale)
            {
                replaced = waiting;
                waiting = null;
                if (currentLive)
                {
                    waiting = goal;
                    preempted = current;
                }
                else
                {
                    current = goal;
                    handNow = true;
                }
            }
        }

        if (stale)
        {
            goal.Fire(GoalEvent.Canceled, "canceled: a goal stamped later was already received", null);
            return;
        }

        replaced?.Fire(GoalEvent.Canceled, "canceled: replaced by a newer goal", null, quiet: true);
        if (handNow)
        {
            Hand(goal);
        }
        else if (preempted is not null)
        {
            CancelHanded(preempted);
        }
    }

    private void PromoteWaiting()
    {
        GoalContext<TGoal, TFeedback, TResult>? next;
        lock (gate)
        {
            if (!accepting || waiting is null || (current is not null && !GoalTransitions.IsTerminal(current.Status)))
            {
                return;
            }

            next = waiting;
            waiting = null;
            current = next;
        }

        Hand(next);
    }

    /// <summary>Gives a goal to the user: the execute delegate on the thread pool, or the adapter's hook here on the queue.</summary>
    private void Hand(GoalContext<TGoal, TFeedback, TResult> goal)
    {
        if (onGoal is not null)
        {
            onGoal(goal);
        }
        else
        {
            _ = Task.Run(() => RunAsync(goal));
        }
    }

    private Task RunAsync(GoalContext<TGoal, TFeedback, TResult> goal) =>
        !goal.Start()
            ? Task.CompletedTask
            : GoalExecution.RunAsync(
                () => execute!(goal),
                () => goal.IsCancelRequested,
                result => goal.Finish(result ?? new TResult()),
                () => goal.Fire(GoalEvent.Canceled, "canceled", null, quiet: true),
                e =>
                {
                    Log.Error($"Goal {goal.Id} of {ActionName} failed.", e);
                    goal.Fire(GoalEvent.Abort, e.Message, null, quiet: true);
                });

    private void OnCancel(GoalID request)
    {
        string id = request.id ?? "";
        Time stamp = request.stamp ?? RosTime.Zero();
        bool all = id.Length == 0 && RosTime.IsZero(stamp);
        var handed = new List<GoalContext<TGoal, TFeedback, TResult>>();
        GoalContext<TGoal, TFeedback, TResult>? unhanded = null;
        lock (gate)
        {
            if (!accepting)
            {
                return;
            }

            foreach (Tracked entry in goals)
            {
                GoalContext<TGoal, TFeedback, TResult> goal = entry.Context;
                if (GoalTransitions.IsTerminal(goal.Status)
                    || !(all || goal.Id == id || (!RosTime.IsZero(stamp) && RosTime.Compare(goal.Stamp, stamp) <= 0)))
                {
                    continue;
                }

                if (goal == waiting)
                {
                    waiting = null;
                    unhanded = goal;
                }
                else
                {
                    handed.Add(goal);
                }
            }

            if (id.Length > 0 && !goalsById.ContainsKey(id))
            {
                Remember(new GoalID { id = id, stamp = RosTime.Copy(stamp) });
            }

            if (RosTime.Compare(stamp, lastCancel) > 0)
            {
                lastCancel = RosTime.Copy(stamp);
            }
        }

        // A goal still waiting for its turn was never the user's: it ends here, without a hook.
        unhanded?.Fire(GoalEvent.Canceled, "canceled before it started", null, quiet: true);
        foreach (GoalContext<TGoal, TFeedback, TResult> goal in handed)
        {
            CancelHanded(goal);
        }

        statusOnChange.Request();
    }

    private void CancelHanded(GoalContext<TGoal, TFeedback, TResult> goal)
    {
        if (goal.RequestCancel(out ActionStatus reached))
        {
            onCancelRequested?.Invoke(goal, reached);
        }
    }

    private void Remember(GoalID cancel)
    {
        if (remembered.ContainsKey(cancel.id))
        {
            return;
        }

        while (rememberedOrder.Count >= RememberedCancelLimit)
        {
            remembered.Remove(rememberedOrder.Dequeue());
        }

        remembered.Add(cancel.id, new RememberedCancel(cancel, Stopwatch.GetTimestamp()));
        rememberedOrder.Enqueue(cancel.id);
    }

    private void OnTick()
    {
        long now = Stopwatch.GetTimestamp();
        long retention = (long)(Options.StatusRetention.TotalSeconds * Stopwatch.Frequency);
        lock (gate)
        {
            // One pass: removing each expired goal by itself is quadratic in a burst's thousands.
            goals.RemoveAll(entry =>
            {
                bool expired = entry.EndedAt != 0 && now - entry.EndedAt >= retention;
                if (expired)
                {
                    goalsById.Remove(entry.Context.Id);
                }

                return expired;
            });

            // A remembered cancel is listed as recalling, as actionlib lists it, for as long as an ended goal.
            while (rememberedOrder.Count > 0
                && (!remembered.TryGetValue(rememberedOrder.Peek(), out RememberedCancel? oldest) || now - oldest.At >= retention))
            {
                remembered.Remove(rememberedOrder.Dequeue());
            }
        }

        PublishStatus();
    }

    private GoalStatus[] SnapshotStatuses()
    {
        GoalContext<TGoal, TFeedback, TResult>[] tracked;
        GoalStatus[] placeholders;
        lock (gate)
        {
            tracked = goals.Select(g => g.Context).ToArray();
            placeholders = remembered.Values
                .Select(r => new GoalStatus { goal_id = r.Cancel, status = GoalStatus.RECALLING, text = "canceled before it arrived" })
                .ToArray();
        }

        return tracked.Select(g => g.Snapshot()).Concat(placeholders).ToArray();
    }

    private Header NextHeader() => new() { seq = (uint)Interlocked.Increment(ref seq), stamp = RosTime.Now() };

    private void TryPublish(string? publication, Message message, string what, bool exempt = false, TimeSpan? wait = null)
    {
        if (publication is null)
        {
            return;
        }

        try
        {
            if (exempt)
            {
                _ = socket.PublishExempt(publication, message, track: false);
            }
            else if (wait is { } longest)
            {
                socket.PublishWaitingAtMost(publication, message, longest);
            }
            else
            {
                socket.Publish(publication, message);
            }
        }
        catch (RosConnectionException e)
        {
            Log.Debug($"{ActionName}: {what} could not be published: {e.Message}");
        }
        catch (RosSendQueueFullException e)
        {
            Log.Warn($"{ActionName}: {what} could not be published: {e.Message}");
        }
        catch (ArgumentException)
        {
            // Withdrawn by Stop meanwhile: nobody is listening for it any more.
        }
    }

    /// <summary>A goal in the status list; <see cref="EndedAt"/> (Stopwatch ticks, guarded by the server's gate) starts its retention.</summary>
    private sealed class Tracked
    {
        public Tracked(GoalContext<TGoal, TFeedback, TResult> context)
        {
            Context = context;
        }

        public GoalContext<TGoal, TFeedback, TResult> Context { get; }

        public long EndedAt { get; set; }
    }

    /// <summary>A cancel for a goal not seen yet, and when (Stopwatch ticks) it came.</summary>
    private sealed record RememberedCancel(GoalID Cancel, long At);
}

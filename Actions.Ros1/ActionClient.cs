namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// An actionlib (ROS 1) action client over rosbridge topics. Any number of goals may be under way
/// at once; each is a <see cref="GoalHandle{TFeedback, TResult}"/> with its own unique id, and
/// the status, feedback and result of each are matched to it by that id.
/// </summary>
/// <remarks>
/// The client knows a server exists once a status array arrives on <c>&lt;action&gt;/status</c>.
/// A goal is published as soon as that is so; a goal that hears of no server within
/// <see cref="ServerTimeout"/> ends <see cref="ActionStatus.LOST"/>, as does every live goal when
/// the socket closes or its connection is lost, a goal sent while the socket is reconnecting, and
/// a goal the server listed and then stopped listing for that long. A goal that had not gone out
/// when the connection broke is never sent on the next one.
/// </remarks>
/// <example>
/// <code>
/// var client = new ActionClient&lt;FibonacciGoal, FibonacciFeedback, FibonacciResult&gt;(socket, "/fibonacci");
/// var goal = await client.SendGoalAsync(new FibonacciGoal { order = 10 }, ct);
/// await foreach (var feedback in goal.ReadFeedbackAsync(ct)) { … }
/// var result = await goal.GetResultAsync(TimeSpan.FromSeconds(30), ct);
/// </code>
/// </example>
/// <typeparam name="TGoal">The goal message type (<c>pkg/FooGoal</c>).</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class ActionClient<TGoal, TFeedback, TResult> : IDisposable, IAsyncDisposable
    where TGoal : Message, new()
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    private static readonly GoalIds Ids = new();
    private readonly RosSocket socket;
    private readonly ActionlibTopics topics;
    private readonly object gate = new();
    private readonly Dictionary<string, Tracked> goals = new(StringComparer.Ordinal);
    private readonly List<string> subscriptions = new();
    private TaskCompletionSource<bool> nextStatus = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private long serverTimeoutTicks = TimeSpan.FromSeconds(1).Ticks;
    private long lastStatusAt;

    // When a status array last arrived on the connection — stamped before it waits its turn
    // behind feedback on the client's queue, so a busy client never takes a live server for gone.
    private long lastStatusArrivedAt;

    // How many server timeouts of silence end the goals under way (see LoseGoalsOfASilentServer).
    private const int SilenceFactor = 5;
    private Timer? watchdog;
    private bool started;
    private bool disposed;
    private string? goalPublication;
    private string? cancelPublication;

    /// <summary>A client of the action <paramref name="actionName"/> on <paramref name="socket"/>.</summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action, for example <c>/fibonacci</c>; its topics are <c>/fibonacci/goal</c> and so on.</param>
    /// <param name="actionType">
    /// The actionlib action type, <c>pkg/FooAction</c>; by default derived from
    /// <typeparamref name="TGoal"/>'s name (<c>pkg/FooGoal</c>).
    /// </param>
    /// <remarks>Nothing is sent until the first goal or <see cref="WaitForServerAsync"/>.</remarks>
    public ActionClient(RosSocket socket, string actionName, string? actionType = null)
    {
        this.socket = socket ?? throw new ArgumentNullException(nameof(socket));
        topics = ActionlibTopics.For<TGoal>(actionName, actionType);
    }

    /// <summary>The action's name.</summary>
    public string ActionName => topics.ActionName;

    /// <summary>The actionlib action type, <c>pkg/FooAction</c>.</summary>
    public string ActionType => topics.ActionType;

    /// <summary>
    /// How long to wait to hear from the server: a goal is sent only once a status array has
    /// arrived within this time, and ends <see cref="ActionStatus.LOST"/> if none arrives within
    /// this time after the connection is open. One second unless set.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">The value is not positive.</exception>
    public TimeSpan ServerTimeout
    {
        get => TimeSpan.FromTicks(Interlocked.Read(ref serverTimeoutTicks));
        set
        {
            if (value <= TimeSpan.Zero)
            {
                throw new ArgumentOutOfRangeException(nameof(value), value, "The server timeout must be positive.");
            }

            Interlocked.Exchange(ref serverTimeoutTicks, value.Ticks);
        }
    }

    /// <summary>Whether a status array from the server has arrived within <see cref="ServerTimeout"/>.</summary>
    public bool IsServerConnected
    {
        get
        {
            lock (gate)
            {
                return ServerHeardRecently();
            }
        }
    }

    /// <summary>Goals sent and not yet ended.</summary>
    public int ActiveGoals
    {
        get
        {
            lock (gate)
            {
                return goals.Count;
            }
        }
    }

    /// <summary>
    /// Starts listening and waits for the connection, then up to <paramref name="timeout"/> for
    /// a status array on <c>&lt;action&gt;/status</c>, as actionlib's own client does.
    /// </summary>
    /// <remarks>
    /// actionlib also checks that the server's node is connected to the goal, cancel, feedback
    /// and result topics; through rosbridge those connections cannot be seen, so a status array
    /// is the whole proof.
    /// </remarks>
    /// <returns>Whether the server was heard from in time.</returns>
    /// <exception cref="RosConnectionException">The connection cannot be opened, or closes while waiting.</exception>
    public async Task<bool> WaitForServerAsync(TimeSpan timeout, CancellationToken cancellationToken = default)
    {
        Start();
        await socket.ConnectAsync(cancellationToken).ConfigureAwait(false);
        Task heard;
        lock (gate)
        {
            if (ServerHeardRecently())
            {
                return true;
            }

            heard = nextStatus.Task;
        }

        using var wait = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken);
        Task expired = Task.Delay(timeout, wait.Token);
        Task first = await Task.WhenAny(heard, expired, socket.Completion).ConfigureAwait(false);
        wait.Cancel();
        cancellationToken.ThrowIfCancellationRequested();
        if (first == socket.Completion)
        {
            // No server can be heard on a closed socket: say so now, not at the timeout.
            throw new RosConnectionException(socket.Uri, socket.CloseReason?.Message.TrimEnd('.') ?? "the socket is closed");
        }

        return first == heard;
    }

    /// <summary>Waits for the connection, then sends <paramref name="goal"/> as <see cref="SendGoal"/> does.</summary>
    /// <exception cref="RosConnectionException">The connection cannot be opened or is closed.</exception>
    public async Task<GoalHandle<TFeedback, TResult>> SendGoalAsync(TGoal goal, CancellationToken cancellationToken = default)
    {
        await socket.ConnectAsync(cancellationToken).ConfigureAwait(false);
        return SendGoal(goal);
    }

    /// <summary>
    /// Sends <paramref name="goal"/> without waiting. The handle, with the goal's id, exists at
    /// once; the goal is published as soon as the server is known, or ends
    /// <see cref="ActionStatus.LOST"/> after <see cref="ServerTimeout"/> without one.
    /// The callbacks run in order, on the goal's own queue, never on the socket's receive loop.
    /// </summary>
    /// <param name="goal">The goal.</param>
    /// <param name="onFeedback">Sees each feedback for this goal.</param>
    /// <param name="onResult">Sees the end, after the last feedback, before <see cref="GoalHandle{TFeedback, TResult}.Result"/> completes.</param>
    /// <param name="onStatus">Sees each new non-terminal status the server reports for this goal.</param>
    /// <exception cref="RosConnectionException">The socket is closed.</exception>
    public GoalHandle<TFeedback, TResult> SendGoal(
        TGoal goal,
        Action<TFeedback>? onFeedback = null,
        Action<GoalResult<TResult>>? onResult = null,
        Action<ActionStatus>? onStatus = null) =>
        Send(goal, new GoalObserver<TFeedback, TResult>
        {
            Feedback = onFeedback is null ? null : (_, message) => onFeedback(message.feedback),
            Result = onResult is null ? null : (_, _, result) => onResult(result),
            Status = onStatus is null ? null : (_, status, _) => onStatus(status),
        });

    /// <summary>Asks the server to cancel every goal, of any client (a <c>GoalID</c> with an empty id and a zero stamp).</summary>
    public void CancelAllGoals() => _ = Cancel(new GoalID());

    /// <summary>Asks the server to cancel every goal, of any client, stamped at or before <paramref name="utc"/>.</summary>
    public void CancelGoalsAtAndBefore(DateTime utc) => _ = Cancel(new GoalID { stamp = RosTime.From(utc) });

    /// <summary>Stops listening; goals still under way end <see cref="ActionStatus.LOST"/> (the server is not told).</summary>
    public void Dispose()
    {
        Tracked[] live;
        string?[] subscribed;
        lock (gate)
        {
            if (disposed)
            {
                return;
            }

            disposed = true;
            socket.ConnectionLost -= OnConnectionLost;
            watchdog?.Dispose();
            live = TakeAllLive();
            subscribed = subscriptions.ToArray<string?>();
            subscriptions.Clear();
        }

        foreach (Tracked goal in live)
        {
            Deliver(goal, null, new GoalResult<TResult>(ActionStatus.LOST, null, "the action client was disposed"));
        }

        ActionlibTopics.Withdraw(socket, subscribed, new[] { goalPublication, cancelPublication });
    }

    /// <inheritdoc />
    public ValueTask DisposeAsync()
    {
        Dispose();
        return default;
    }

    /// <summary>Sends a goal whose events go to <paramref name="observer"/>; the reference API's adapter uses it.</summary>
    internal GoalHandle<TFeedback, TResult> Send(TGoal goal, GoalObserver<TFeedback, TResult> observer)
    {
        if (goal is null)
        {
            throw new ArgumentNullException(nameof(goal));
        }

        // A copy, as the goal is when sent: it may be published later, and the caller may reuse
        // its object for the next goal meanwhile (the reference API does).
        TGoal snapshot = socket.Serializer.Deserialize<TGoal>(socket.Serializer.Serialize(goal));
        Start();
        DateTime now = DateTime.UtcNow;
        string id = Ids.Next(now);
        var message = new WireGoal<TGoal>
        {
            header = new MessageTypes.Std.Header { stamp = RosTime.From(now) },
            goal_id = new GoalID { id = id, stamp = RosTime.From(now) },
            goal = snapshot,
        };
        var handle = new GoalHandle<TFeedback, TResult>(id, now, CancelAsync);
        var tracked = new Tracked(handle, message, observer, new SerialQueue(socket.LogSink, $"actionlib goal {id}"));
        bool sendNow;
        lock (gate)
        {
            if (disposed)
            {
                throw new ObjectDisposedException(GetType().Name);
            }

            if (socket.State == RosSocketState.Reconnecting)
            {
                // Held for the next connection, it would reach a server that may have restarted
                // and forgotten everything, while this side could not tell it from a lost goal:
                // like a goal caught unsent by the break, it ends LOST and is never sent.
                Deliver(tracked, null, new GoalResult<TResult>(ActionStatus.LOST, null, "the connection to rosbridge was lost and the socket is reconnecting; the goal was not sent"));
                return handle;
            }

            goals.Add(id, tracked);
            sendNow = ServerHeardRecently();
            tracked.Sent = sendNow;
        }

        if (sendNow)
        {
            Publish(tracked);
        }
        else
        {
            _ = LoseUnlessSentAsync(tracked);
        }

        return handle;
    }

    /// <summary>Subscribes to the server's topics and advertises the client's; once.</summary>
    internal void Start()
    {
        lock (gate)
        {
            if (disposed)
            {
                throw new ObjectDisposedException(GetType().Name);
            }

            if (started)
            {
                return;
            }

            // Subscriptions go out before the goal publisher, and the bridge handles one client's
            // operations in order: nothing the server answers can come before we listen.
            // One queue for the three topics: a goal's feedback, published before its result, is
            // also handled before it, as the server sent them.
            var incoming = new SerialQueue(socket.LogSink, $"actionlib client {topics.ActionName}");
            subscriptions.Add(socket.Subscribe<GoalStatusArray>(
                topics.Status,
                ActionlibTopics.StatusType,
                status =>
                {
                    Volatile.Write(ref lastStatusArrivedAt, Stopwatch.GetTimestamp());
                    incoming.Post(() => OnStatus(status));
                },
                queue_length: 0));
            subscriptions.Add(socket.Subscribe<WireFeedback<TFeedback>>(topics.Feedback, topics.FeedbackType, OnFeedback, queue_length: 0, queue: incoming));
            subscriptions.Add(socket.Subscribe<WireResult<TResult>>(topics.Result, topics.ResultType, OnResult, queue_length: 0, queue: incoming));
            // No queue_size: rosbridge's default publisher queue (100) keeps a burst of goals.
            goalPublication = socket.Advertise(topics.Goal, topics.GoalType);
            cancelPublication = socket.Advertise(topics.Cancel, ActionlibTopics.CancelType);
            started = true;
            // ROS 1 has no goodbye: a server that vanishes just stops publishing its status.
            TimeSpan period = TimeSpan.FromTicks(Math.Max(ServerTimeout.Ticks / 4, TimeSpan.FromMilliseconds(50).Ticks));
            watchdog = new Timer(static s => ((ActionClient<TGoal, TFeedback, TResult>)s!).LoseGoalsOfASilentServer(), this, period, period);
        }

        // With reconnect on, a broken connection does not close the socket, but the goals' messages
        // in flight are gone: they end LOST just the same, and the client goes on with new goals.
        socket.ConnectionLost += OnConnectionLost;
        _ = socket.Completion.ContinueWith(
            _ => OnSocketClosed(),
            CancellationToken.None,
            TaskContinuationOptions.ExecuteSynchronously,
            TaskScheduler.Default);
    }

    /// <summary>Ends as LOST every goal of a server that has published no status for <see cref="ServerTimeout"/>.</summary>
    private void LoseGoalsOfASilentServer()
    {
        Tracked[] silent;
        lock (gate)
        {
            // Five times the server timeout: a busy client reads status late, and taking a live
            // server for gone ends goals that would have succeeded.
            long silentFor = Stopwatch.GetTimestamp() - Volatile.Read(ref lastStatusArrivedAt);
            if (Volatile.Read(ref lastStatusArrivedAt) == 0 || silentFor < SilenceFactor * ServerTimeout.TotalSeconds * Stopwatch.Frequency)
            {
                return;
            }

            silent = goals.Values.ToArray();
            foreach (Tracked goal in silent)
            {
                goals.Remove(goal.Handle.GoalId);
            }
        }

        foreach (Tracked goal in silent)
        {
            Deliver(goal, null, new GoalResult<TResult>(ActionStatus.LOST, null, $"the action server on {topics.ActionName} stopped publishing its status for {SilenceFactor * ServerTimeout.TotalSeconds:0.###} s"));
        }
    }

    private bool ServerHeardRecently()
    {
        long at = Volatile.Read(ref lastStatusArrivedAt);
        return at != 0 && Stopwatch.GetTimestamp() - at < ServerTimeout.TotalSeconds * Stopwatch.Frequency;
    }

    private async Task LoseUnlessSentAsync(Tracked goal)
    {
        try
        {
            // The wait for the server starts once the connection is open, not while it opens.
            await socket.ConnectAsync().ConfigureAwait(false);
            await Task.Delay(ServerTimeout).ConfigureAwait(false);
        }
        catch (RosConnectionException e)
        {
            EndLocally(goal, ActionStatus.LOST, e.Message);
            return;
        }

        lock (gate)
        {
            // Decided under the gate: a status arriving now either sends the goal or finds it gone.
            // A status that arrived but still waits behind feedback will send it too.
            if (goal.Sent || ServerHeardRecently() || !goals.Remove(goal.Handle.GoalId))
            {
                return;
            }
        }

        Deliver(goal, null, new GoalResult<TResult>(ActionStatus.LOST, null, $"no action server is publishing on {topics.Status}"));
    }

    private void Publish(Tracked goal)
    {
        // A goal still queued when its connection breaks has ended LOST with every goal of that
        // connection (OnConnectionLost); it must not go out on the next one, so the writer asks
        // first. The connection number catches a break whose ConnectionLost has not run yet.
        int connection = socket.ConnectionNumber;
        bool Wanted()
        {
            if (socket.ConnectionNumber != connection)
            {
                EndLocally(goal, ActionStatus.LOST, "the connection to rosbridge was lost before the goal was sent");
                return false;
            }

            lock (gate)
            {
                return goals.ContainsKey(goal.Handle.GoalId);
            }
        }

        try
        {
            // Exempt from the publish bound: a goal must be neither dropped nor keep its caller waiting.
            _ = socket.PublishExempt(goalPublication!, goal.Message, track: false, wanted: Wanted);
        }
        catch (RosConnectionException e)
        {
            EndLocally(goal, ActionStatus.LOST, e.Message);
        }
        catch (RosSendQueueFullException e)
        {
            EndLocally(goal, ActionStatus.LOST, e.Message);
        }
        catch (ArgumentException)
        {
            // Disposed meanwhile, and the goal publisher withdrawn.
            EndLocally(goal, ActionStatus.LOST, "the action client was disposed");
        }
    }

    private Task CancelAsync(GoalHandle<TFeedback, TResult> handle) =>
        Cancel(new GoalID { id = handle.GoalId });

    /// <summary>Cancels by actionlib's rules: goals not yet sent end here; the rest is the server's to decide.</summary>
    private Task Cancel(GoalID request)
    {
        Start();
        Tracked[] unsent;
        lock (gate)
        {
            // Removed under the gate, so a status arriving now cannot send them after all.
            unsent = goals.Values.Where(g => !g.Sent && Matches(request, g.Message.goal_id)).ToArray();
            foreach (Tracked goal in unsent)
            {
                goals.Remove(goal.Handle.GoalId);
            }
        }

        foreach (Tracked goal in unsent)
        {
            Deliver(goal, null, new GoalResult<TResult>(ActionStatus.RECALLED, null, "canceled before it was sent to a server"));
        }

        // Only a request for one unsent goal needs nothing from the server.
        if (request.id.Length > 0 && unsent.Length == 1)
        {
            return Task.CompletedTask;
        }

        return socket.PublishExempt(cancelPublication!, request);
    }

    private static bool Matches(GoalID request, GoalID goal) =>
        (request.id.Length == 0 && RosTime.IsZero(request.stamp))
        || request.id == goal.id
        || (!RosTime.IsZero(request.stamp) && RosTime.Compare(goal.stamp, request.stamp) <= 0);

    private void OnStatus(GoalStatusArray array)
    {
        // One read before the gate: an array that waited in the queue past a break must not send
        // a goal made since, which waits for the server on the new connection.
        bool heardOnThisConnection = Volatile.Read(ref lastStatusArrivedAt) != 0;
        var reported = new Dictionary<string, GoalStatus>(StringComparer.Ordinal);
        foreach (GoalStatus status in array.status_list ?? Array.Empty<GoalStatus>())
        {
            if (status?.goal_id?.id is { Length: > 0 } id)
            {
                reported[id] = status;
            }
        }

        var unsent = new List<Tracked>();
        var lost = new List<Tracked>();
        TaskCompletionSource<bool> heard;
        lock (gate)
        {
            lastStatusAt = Stopwatch.GetTimestamp();
            heard = nextStatus;
            nextStatus = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
            foreach (Tracked goal in goals.Values)
            {
                if (!goal.Sent)
                {
                    if (heardOnThisConnection)
                    {
                        goal.Sent = true;
                        unsent.Add(goal);
                    }
                }
                else if (reported.TryGetValue(goal.Handle.GoalId, out GoalStatus? status))
                {
                    goal.MissingSince = 0;
                    goal.Listed = true;
                    Advance(goal, (ActionStatus)status.status, status.text ?? "");
                }
                else if (goal.Listed)
                {
                    // The server dropped a goal whose result we never saw (it restarted, or the
                    // result went astray): give the result a grace period, then stop waiting.
                    if (goal.MissingSince == 0)
                    {
                        goal.MissingSince = lastStatusAt;
                    }
                    else if (lastStatusAt - goal.MissingSince > ServerTimeout.TotalSeconds * Stopwatch.Frequency)
                    {
                        lost.Add(goal);
                    }
                }
            }
        }

        heard.TrySetResult(true);
        foreach (Tracked goal in unsent)
        {
            Publish(goal);
        }

        foreach (Tracked goal in lost)
        {
            EndLocally(goal, ActionStatus.LOST, $"the action server on {topics.ActionName} no longer lists goal {goal.Handle.GoalId}");
        }
    }

    private void OnFeedback(WireFeedback<TFeedback> message)
    {
        if (message.status?.goal_id?.id is not { Length: > 0 } id)
        {
            return;
        }

        lock (gate)
        {
            // Another client's goal, or one of ours that has ended.
            if (!goals.TryGetValue(id, out Tracked? goal))
            {
                return;
            }

            Advance(goal, (ActionStatus)message.status.status, message.status.text ?? "");
            goal.Queue.Post(() =>
            {
                goal.Handle.AddFeedback(message.feedback);
                goal.Observer.Feedback?.Invoke(goal.Handle, message);
            });
        }
    }

    private void OnResult(WireResult<TResult> message)
    {
        if (message.status?.goal_id?.id is not { Length: > 0 } id)
        {
            return;
        }

        Tracked? goal;
        lock (gate)
        {
            if (!goals.TryGetValue(id, out goal))
            {
                return;
            }

            goals.Remove(id);
        }

        var status = (ActionStatus)message.status.status;
        string text = message.status.text ?? "";
        if (!GoalTransitions.IsTerminal(status) || status == ActionStatus.LOST)
        {
            // The result ends the goal whatever it says; a status that is not an end is the server's
            // defect. LOST, not ABORTED: ABORTED would claim the server gave up on the goal, while
            // all the client knows is that it cannot tell how the goal ended — actionlib's LOST.
            string code = Enum.IsDefined(typeof(ActionStatus), status) ? status.ToString() : $"{(int)status}, which is no actionlib_msgs/GoalStatus code (0 to 9)";
            text = $"the server ended the goal with the status {code}" + (text.Length > 0 ? ": " + text : "");
            status = ActionStatus.LOST;
        }

        Deliver(goal, message, new GoalResult<TResult>(status, message.result, text));
    }

    private void OnSocketClosed()
    {
        lock (gate)
        {
            watchdog?.Dispose();
        }

        LoseLiveGoals(socket.CloseReason?.Message ?? "the connection to rosbridge was closed");
    }

    private void OnConnectionLost(object? sender, RosConnectionException lost)
    {
        // A status heard on the broken connection says nothing about the next one: goals wait
        // for the server to be heard again before they are sent.
        Volatile.Write(ref lastStatusArrivedAt, 0);
        LoseLiveGoals(lost.Message);
    }

    private void LoseLiveGoals(string reason)
    {
        Tracked[] live;
        lock (gate)
        {
            live = TakeAllLive();
        }

        foreach (Tracked goal in live)
        {
            Deliver(goal, null, new GoalResult<TResult>(ActionStatus.LOST, null, reason));
        }
    }

    /// <summary>Takes a newer status of a live goal; an older report that arrived late is ignored. Caller holds the gate.</summary>
    private static void Advance(Tracked goal, ActionStatus status, string text)
    {
        // A terminal status in the array announces the result; the goal ends when the result arrives.
        if (GoalTransitions.IsTerminal(status) || status == goal.Status || !GoalTransitions.CanReach(goal.Status, status))
        {
            return;
        }

        goal.Status = status;
        goal.Queue.Post(() =>
        {
            goal.Handle.SetStatus(status, text);
            goal.Observer.Status?.Invoke(goal.Handle, status, text);
        });
    }

    private void EndLocally(Tracked goal, ActionStatus status, string text)
    {
        lock (gate)
        {
            if (!goals.Remove(goal.Handle.GoalId))
            {
                return;
            }
        }

        Deliver(goal, null, new GoalResult<TResult>(status, null, text));
    }

    private Tracked[] TakeAllLive()
    {
        Tracked[] live = goals.Values.ToArray();
        goals.Clear();
        return live;
    }

    private static void Deliver(Tracked goal, WireResult<TResult>? message, GoalResult<TResult> result) =>
        goal.Queue.Post(() =>
        {
            try
            {
                goal.Observer.Result?.Invoke(goal.Handle, message, result);
            }
            finally
            {
                goal.Handle.Complete(result);
            }
        });

    /// <summary>A goal of this client that has not ended; every field but the queue is guarded by the client's gate.</summary>
    private sealed class Tracked
    {
        public Tracked(GoalHandle<TFeedback, TResult> handle, WireGoal<TGoal> message, GoalObserver<TFeedback, TResult> observer, SerialQueue queue)
        {
            Handle = handle;
            Message = message;
            Observer = observer;
            Queue = queue;
        }

        public GoalHandle<TFeedback, TResult> Handle { get; }

        public WireGoal<TGoal> Message { get; }

        public GoalObserver<TFeedback, TResult> Observer { get; }

        /// <summary>The goal's own queue: its handle and callbacks change there, in order.</summary>
        public SerialQueue Queue { get; }

        public bool Sent { get; set; }

        public ActionStatus Status { get; set; } = ActionStatus.PENDING;

        /// <summary>Whether the server has listed the goal in a status array.</summary>
        public bool Listed { get; set; }

        /// <summary>Since when (Stopwatch ticks) a server that listed the goal has not; 0 while listed.</summary>
        public long MissingSince { get; set; }
    }
}

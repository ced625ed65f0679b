namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;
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
public sealed class ActionClient<TGoal, TFeedback, TResult> : IActionClient<TGoal, TFeedback, TResult>
    where TGoal : Message, new()
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    private static readonly GoalIds Ids = new();
    private readonly RosSocket socket;
    private readonly ActionlibTopics topics;

    // The owner of this client's goals: every decision about them is made on its loop.
    private readonly ClientEngine<ActionStatus, WireGoal<TGoal>, WireFeedback<TFeedback>, WireResult<TResult>> engine;

    /// <summary>A client of the action <paramref name="actionName"/> on <paramref name="socket"/>.</summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action, for example <c>/fibonacci</c>; its topics are <c>/fibonacci/goal</c> and so on.</param>
    /// <param name="actionType">
    /// The actionlib action type, <c>pkg/FooAction</c>; by default derived from
    /// <typeparamref name="TGoal"/>'s name (<c>pkg/FooGoal</c>).
    /// </param>
    /// <remarks>Nothing is sent until the first goal or <see cref="WaitForServerAsync"/>.</remarks>
    public ActionClient(RosSocket socket, string actionName, string? actionType = null)
        : this(socket, actionName, actionType, null)
    {
    }

    /// <summary>As the public constructor, on the clock <paramref name="time"/> (tests pass a fake one).</summary>
    internal ActionClient(RosSocket socket, string actionName, string? actionType, TimeProvider? time)
    {
        this.socket = socket ?? throw new ArgumentNullException(nameof(socket));
        topics = ActionlibTopics.For<TGoal>(actionName, actionType);
        engine = new(ActionClientDialect.For(topics), new ActionClientWire<TGoal, TFeedback, TResult>(socket, topics), socket.LogSink, $"actionlib client {topics.ActionName}", time);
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
        get => engine.ServerTimeout;
        set
        {
            if (value <= TimeSpan.Zero)
            {
                throw new ArgumentOutOfRangeException(nameof(value), value, "The server timeout must be positive.");
            }

            engine.ServerTimeout = value;
        }
    }

    /// <summary>Whether a status array from the server has arrived within <see cref="ServerTimeout"/>.</summary>
    public bool IsServerConnected => engine.IsServerHeard;

    /// <summary>Goals sent and not yet ended.</summary>
    public int ActiveGoals => engine.ActiveGoals;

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
        engine.Start();
        await socket.ConnectAsync(cancellationToken).ConfigureAwait(false);
        using var wait = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken);
        Task<bool> heard = engine.NextServerReportAsync(wait.Token);
        Task expired = Delay(timeout, wait.Token);
        Task first = await Task.WhenAny(heard, expired, socket.Completion).ConfigureAwait(false);
        wait.Cancel();
        cancellationToken.ThrowIfCancellationRequested();
        if (first == heard)
        {
            return await heard.ConfigureAwait(false);
        }

        if (first == socket.Completion)
        {
            // No server can be heard on a closed socket: say so now, not at the timeout.
            throw new RosConnectionException(socket.Uri, socket.CloseReason?.Message.TrimEnd('.') ?? "the socket is closed");
        }

        return false;
    }

    /// <inheritdoc />
    async Task<IGoalHandle<TFeedback, TResult>> IActionClient<TGoal, TFeedback, TResult>.SendGoalAsync(TGoal goal, CancellationToken cancellationToken) =>
        await SendGoalAsync(goal, cancellationToken).ConfigureAwait(false);

    /// <summary>Waits for the connection, then sends <paramref name="goal"/> as <see cref="SendGoal(TGoal, Action{TFeedback}?, Action{GoalResult{TResult}}?, Action{ActionStatus}?)"/> does.</summary>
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

    /// <summary>
    /// Sends <paramref name="goal"/> as <see cref="SendGoal(TGoal, Action{TFeedback}?, Action{GoalResult{TResult}}?, Action{ActionStatus}?)"/>
    /// does, telling <paramref name="observer"/> of its statuses, and of its feedback and result in
    /// the envelopes they travelled in (their header and the goal's <c>GoalStatus</c>).
    /// </summary>
    /// <exception cref="RosConnectionException">The socket is closed.</exception>
    public GoalHandle<TFeedback, TResult> SendGoal(TGoal goal, GoalObserver<TFeedback, TResult> observer) =>
        Send(goal, observer ?? throw new ArgumentNullException(nameof(observer)));

    /// <summary>
    /// Subscribes to the action's topics and advertises the goal and cancel topics now, rather than
    /// at the first goal, so that the server is already known when it is sent (opening the
    /// connection if need be). Once; later calls do nothing.
    /// </summary>
    /// <exception cref="ObjectDisposedException">The client was disposed.</exception>
    public void Start() => engine.Start();

    /// <summary>Asks the server to cancel every goal, of any client (a <c>GoalID</c> with an empty id and a zero stamp).</summary>
    public void CancelAllGoals() => Unawaited.Observe(Cancel(CancelRequest.All));

    /// <summary>Asks the server to cancel every goal, of any client, stamped at or before <paramref name="utc"/>.</summary>
    public void CancelGoalsAtAndBefore(DateTime utc) => Unawaited.Observe(Cancel(new CancelRequest(null, utc)));

    /// <summary>Stops listening; goals still under way end <see cref="ActionStatus.LOST"/> (the server is not told).</summary>
    public void Dispose() => engine.Dispose();

    /// <inheritdoc />
    public ValueTask DisposeAsync()
    {
        Dispose();
        return default;
    }

    /// <summary>The engine, for tests that step it.</summary>
    internal ClientEngine<ActionStatus, WireGoal<TGoal>, WireFeedback<TFeedback>, WireResult<TResult>> Engine => engine;

    private GoalHandle<TFeedback, TResult> Send(TGoal goal, GoalObserver<TFeedback, TResult> observer)
    {
        if (goal is null)
        {
            throw new ArgumentNullException(nameof(goal));
        }

        // A copy, as the goal is when sent: it may be published later, and the caller may reuse
        // its object for the next goal meanwhile (the reference API does).
        TGoal snapshot = MessageCopy.Of(socket, goal);
        engine.Start();
        DateTime now = engine.Time.GetUtcNow().UtcDateTime;
        string id = Ids.Next(now);
        var message = new WireGoal<TGoal>
        {
            header = new MessageTypes.Std.Header { stamp = RosTime.From(now) },
            goal_id = new GoalID { id = id, stamp = RosTime.From(now) },
            goal = snapshot,
        };
        var handle = new GoalHandle<TFeedback, TResult>(id, now, h => Cancel(new CancelRequest(h.GoalId, null)));
        engine.Send(
            new(id, now, message, new ActionClientGoal<TFeedback, TResult>(handle, observer), new SerialQueue(socket.LogSink, $"actionlib goal {id}"), ActionStatus.PENDING),
            socket.State == RosSocketState.Reconnecting);
        return handle;
    }

    private Task Cancel(CancelRequest request)
    {
        engine.Start();
        return engine.CancelAsync(request);
    }

    private Task Delay(TimeSpan timeout, CancellationToken cancellationToken) =>
#if NET8_0_OR_GREATER
        Task.Delay(timeout, engine.Time, cancellationToken);
#else
        engine.Time.Delay(timeout, cancellationToken);
#endif
}

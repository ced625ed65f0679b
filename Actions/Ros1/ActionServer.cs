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
/// goals on the new connection, and publishes the status array as soon as it is back.
/// </remarks>
/// <typeparam name="TGoal">The goal message type (<c>pkg/FooGoal</c>).</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class ActionServer<TGoal, TFeedback, TResult> : IActionServer
    where TGoal : Message, new()
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    private static readonly GoalIds Ids = new();
    private readonly RosSocket socket;
    private readonly ActionlibTopics topics;
    private readonly ActionServerWire<TResult, TFeedback> wire;

    // Goals and cancels are read off the wire on one queue, so they reach the engine in the order
    // they arrived on the connection, never from the socket's receive loop.
    private readonly SerialQueue incoming;
    private int started;
    private int stopped;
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
        : this(socket, actionName, options, ServerHandlers<ActionStatus, GoalEvent>.Managed(execute ?? throw new ArgumentNullException(nameof(execute)), validate is null ? null : (GoalContext<TGoal, TFeedback, TResult> goal) => validate(goal.Goal), admitAtHandOver: false))
    {
    }

    /// <summary>
    /// A server whose goals are driven by hand, as ROS#'s API drives them: <paramref name="onGoal"/>
    /// is handed each goal (under <see cref="GoalPolicy.Simple"/>, when its turn comes) and moves it
    /// on with the context's transitions — <see cref="GoalContext{TGoal, TFeedback, TResult}.SetAccepted"/>
    /// or <see cref="GoalContext{TGoal, TFeedback, TResult}.SetRejected"/>, then an end.
    /// <paramref name="onCancelRequested"/> sees each cancel of a goal handed over, with the state
    /// it led to (<see cref="ActionStatus.RECALLING"/> or <see cref="ActionStatus.PREEMPTING"/>).
    /// Both run one at a time, in order, on the server's own queue, never on the socket's receive
    /// loop, so they may block; a goal canceled while it waits for its turn ends recalled unseen.
    /// </summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action, for example <c>/fibonacci</c>.</param>
    /// <param name="onGoal">Takes a goal handed over; it must end the goal, now or later, through its context.</param>
    /// <param name="onCancelRequested">Sees each cancel of a goal handed over; <c>null</c> to watch the context's token instead.</param>
    /// <param name="options">Policy, status timing, type and log; <see cref="ActionServerOptions.Default"/> if <c>null</c>.</param>
    public ActionServer(
        RosSocket socket,
        string actionName,
        Action<GoalContext<TGoal, TFeedback, TResult>> onGoal,
        Action<GoalContext<TGoal, TFeedback, TResult>, ActionStatus>? onCancelRequested,
        ActionServerOptions? options = null)
        : this(socket, actionName, options, ServerHandlers<ActionStatus, GoalEvent>.HandDriven(onGoal ?? throw new ArgumentNullException(nameof(onGoal)), onCancelRequested))
    {
    }

    private ActionServer(RosSocket socket, string actionName, ActionServerOptions? options, ServerHandlers<ActionStatus, GoalEvent> handlers)
    {
        this.socket = socket ?? throw new ArgumentNullException(nameof(socket));
        Options = options ?? ActionServerOptions.Default;
        Options.Validate();
        topics = ActionlibTopics.For<TGoal>(actionName, Options.ActionType);
        Log = Options.Log is { } log ? new LogSink(null, log) : socket.LogSink;
        incoming = new SerialQueue(Log, $"action server {topics.ActionName}");
        wire = new ActionServerWire<TResult, TFeedback>(socket, topics, Options.Clock);
        Engine = new ServerCore<ActionStatus, GoalEvent>(
            topics.ActionName,
            ActionServerDialect.Instance,
            Options.Policy == GoalPolicy.Simple ? ServerPolicy.Simple : ServerPolicy.Concurrent,
            handlers,
            wire,
            Log,
            Options.Clock,
            new StatusArray<ActionStatus, GoalEvent>(wire, Options.StatusPeriod, Options.StatusRetention));
        wire.Log = Engine.Log;
    }

    /// <summary>The action's name.</summary>
    public string ActionName => topics.ActionName;

    /// <summary>The actionlib action type, <c>pkg/FooAction</c>.</summary>
    public string ActionType => topics.ActionType;

    /// <summary>How this server behaves.</summary>
    public ActionServerOptions Options { get; }

    /// <summary>Goals received and not yet ended.</summary>
    public int ActiveGoals => Engine.ActiveGoals;

    internal LogSink Log { get; }

    /// <summary>A copy of <paramref name="feedback"/> as it is now (through the socket's serializer), for the owner to publish later.</summary>
    internal TFeedback Snapshot(TFeedback feedback) => MessageCopy.Of(socket, feedback);

    // A stopped server's owner loop has ended: a Start then would advertise topics nobody serves.
    private void ThrowIfStopped()
    {
        if (Volatile.Read(ref stopped) == 1)
        {
            throw new ObjectDisposedException(GetType().Name, $"The action server of {ActionName} was stopped; create a new one to serve the action again.");
        }
    }

    /// <summary>The owner of this server's goals.</summary>
    internal ServerCore<ActionStatus, GoalEvent> Engine { get; }

    /// <summary>Advertises the status, feedback and result topics and subscribes to goals and cancels; goals arrive from then on.</summary>
    /// <exception cref="RosConnectionException">The socket is closed.</exception>
    /// <exception cref="ObjectDisposedException">The server was stopped; its owner loop has ended, so a new server must take over.</exception>
    public void Start()
    {
        ThrowIfStopped();
        if (Interlocked.Exchange(ref started, 1) != 0)
        {
            return;
        }

        try
        {
            wire.Advertise();
        }
        catch (RosConnectionException)
        {
            // Nothing went out on a closed socket: a later Start may try again.
            Interlocked.Exchange(ref started, 0);
            throw;
        }

        goalSubscription = socket.Subscribe<WireGoal<TGoal>>(topics.Goal, topics.GoalType, OnGoal, incoming, queue_length: 0);
        cancelSubscription = socket.Subscribe<GoalID>(topics.Cancel, ActionlibTopics.CancelType, OnCancel, incoming, queue_length: 0);
        socket.ConnectionLost += OnConnectionLost;
        socket.StateChanged += OnStateChanged;
        Engine.Start();
        _ = socket.Completion.ContinueWith(
            _ => Engine.StopTimers(),
            CancellationToken.None,
            TaskContinuationOptions.ExecuteSynchronously,
            TaskScheduler.Default);
    }

    /// <summary>
    /// Stops taking goals, ends every goal still under way (rejected if it was never taken on,
    /// aborted if it was, with the reason that the server stopped), publishes the last status and
    /// withdraws the topics.
    /// </summary>
    public async Task StopAsync()
    {
        if (Interlocked.Exchange(ref stopped, 1) != 0)
        {
            await Engine.Completion.ConfigureAwait(false);
            return;
        }

        bool wasStarted = Interlocked.Exchange(ref started, 0) == 1;
        if (wasStarted)
        {
            socket.ConnectionLost -= OnConnectionLost;
            socket.StateChanged -= OnStateChanged;
            ActionlibTopics.Withdraw(socket, new[] { goalSubscription, cancelSubscription }, Array.Empty<string?>());
        }

        await Engine.StopAsync("the action server stopped").ConfigureAwait(false);
        wire.Withdraw();
    }

    /// <inheritdoc />
    public async ValueTask DisposeAsync() => await StopAsync().ConfigureAwait(false);

    /// <summary>Publishes the status array now: every goal tracked, with its id, stamp, status and text.</summary>
    public void PublishStatus() => Engine.PublishStatus();

    private void OnGoal(WireGoal<TGoal> message)
    {
        GoalID requested = message.goal_id ?? new GoalID();
        string id = string.IsNullOrEmpty(requested.id) ? Ids.Next(Options.Clock.GetUtcNow().UtcDateTime) : requested.id;
        Time stamp = RosTime.IsZero(requested.stamp) ? ActionServerDialect.Now(Options.Clock) : RosTime.Copy(requested.stamp);
        var goal = new ServerGoal<ActionStatus, GoalEvent>(id, ActionServerDialect.Nanoseconds(stamp), ActionServerDialect.Instance);
        _ = new GoalContext<TGoal, TFeedback, TResult>(this, goal, stamp, message.goal ?? new TGoal());
        Engine.Arrive(goal, () => Log.Debug($"Ignored goal {id} of {ActionName}: a goal with that id is already tracked."));
    }

    private void OnCancel(GoalID request) => Engine.Cancel(request.id ?? "", ActionServerDialect.Nanoseconds(request.stamp));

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
        Engine.ConnectionLost("the connection to rosbridge was lost");

    private void OnStateChanged(object? sender, RosSocketState state)
    {
        if (state == RosSocketState.Connected)
        {
            Engine.Reconnected();
        }
    }
}

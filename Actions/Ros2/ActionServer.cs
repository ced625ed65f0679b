namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// A ROS 2 action server over rosbridge (<c>advertise_action</c>). Each goal has its own
/// <see cref="GoalContext{TGoal, TFeedback, TResult}"/>; goals run side by side, or one at a time
/// with <see cref="GoalPolicy.Queued"/> (<see cref="ActionServerOptions.Policy"/>).
/// </summary>
/// <remarks>
/// <para>
/// The execute delegate's outcome ends the goal: returning a result succeeds it — or, if a
/// cancel was asked for meanwhile, cancels it with that result as the partial one; throwing
/// <see cref="OperationCanceledException"/> after a cancel cancels it; any other exception aborts
/// it (status 6; the exception is logged, since rosbridge carries no error text from an
/// advertiser). A goal already ended through the context keeps its end.
/// </para>
/// <para>
/// A server made with a goal handler instead (the hand-driven constructor) drives each goal
/// itself through its context, as ROS#'s API does: the handler and the cancel handler run one
/// at a time, in order, on the server's own queue, never on the socket's receive loop, so they
/// may block.
/// </para>
/// </remarks>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class ActionServer<TGoal, TFeedback, TResult> : IActionServer
    where TGoal : Message
    where TFeedback : Message
    where TResult : Message, new()
{
    private readonly RosSocket socket;
    private int started;
    private int stopped;

    /// <summary>A server of <paramref name="actionName"/> that runs <paramref name="execute"/> for each accepted goal.</summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action, for example <c>/fibonacci</c>.</param>
    /// <param name="execute">Does the work of one goal; see the remarks for how its outcome ends the goal.</param>
    /// <param name="actionType">The ROS 2 action type; by default derived from <typeparamref name="TGoal"/>'s name.</param>
    /// <param name="validate">Returns <c>null</c> to accept a goal, or why it is refused: the client sees it aborted (status 6) at once, and the reason is logged (rosbridge carries no text from an advertiser).</param>
    public ActionServer(
        RosSocket socket,
        string actionName,
        Func<GoalContext<TGoal, TFeedback, TResult>, Task<TResult>> execute,
        string? actionType = null,
        Func<TGoal, string?>? validate = null)
        : this(socket, actionName, execute, ActionServerOptions.Default with { ActionType = actionType }, validate)
    {
    }

    /// <summary>A server of <paramref name="actionName"/> that runs <paramref name="execute"/> for each accepted goal, as <paramref name="options"/> say.</summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action, for example <c>/fibonacci</c>.</param>
    /// <param name="execute">Does the work of one goal; see the remarks for how its outcome ends the goal.</param>
    /// <param name="options">Policy and type; <see cref="ActionServerOptions.Default"/> if <c>null</c>.</param>
    /// <param name="validate">Returns <c>null</c> to accept a goal, or why it is refused: the client sees it aborted (status 6) at once, and the reason is logged. Under <see cref="GoalPolicy.Queued"/> it runs when the goal's turn comes.</param>
    public ActionServer(
        RosSocket socket,
        string actionName,
        Func<GoalContext<TGoal, TFeedback, TResult>, Task<TResult>> execute,
        ActionServerOptions? options,
        Func<TGoal, string?>? validate = null)
        : this(socket, actionName, options, ServerHandlers<ActionStatus, GoalEvent>.Managed(execute ?? throw new ArgumentNullException(nameof(execute)), validate is null ? null : (GoalContext<TGoal, TFeedback, TResult> goal) => validate(goal.Goal), admitAtHandOver: true))
    {
    }

    /// <summary>
    /// A server whose goals are driven by hand, as ROS#'s API drives them: <paramref name="onGoal"/>
    /// is handed each goal (under <see cref="GoalPolicy.Queued"/>, when its turn comes) and moves
    /// it on with the context's transitions — <see cref="GoalContext{TGoal, TFeedback, TResult}.SetExecuting"/>
    /// or <see cref="GoalContext{TGoal, TFeedback, TResult}.SetRejected"/>, then an end.
    /// <paramref name="onCancelRequested"/> sees each cancel of a goal handed over, with the
    /// status it led to (<see cref="ActionStatus.STATUS_CANCELING"/>); a cancel that comes before
    /// <c>SetExecuting</c> reaches it right after. Both run one at a time, in order, on the
    /// server's own queue.
    /// </summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action, for example <c>/fibonacci</c>.</param>
    /// <param name="onGoal">Takes a goal handed over; it must end the goal, now or later, through its context.</param>
    /// <param name="onCancelRequested">Sees each cancel of a goal handed over; <c>null</c> to watch the context's token instead.</param>
    /// <param name="options">Policy and type; <see cref="ActionServerOptions.Default"/> if <c>null</c>.</param>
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
        if (string.IsNullOrWhiteSpace(actionName))
        {
            throw new ArgumentException("An action name is required.", nameof(actionName));
        }

        Options = options ?? ActionServerOptions.Default;
        if (!Enum.IsDefined(typeof(GoalPolicy), Options.Policy))
        {
            throw new ArgumentException($"Unknown goal policy {Options.Policy}.", nameof(options));
        }

        ActionName = actionName;
        ActionType = Options.ActionType ?? ActionTypeNames.BaseOf<TGoal>();
        Log = Options.Log is { } log ? new LogSink(null, log) : socket.LogSink;
        var wire = new ActionServerWire<TResult, TFeedback>(socket, actionName);
        Engine = new ServerCore<ActionStatus, GoalEvent>(
            actionName,
            ActionServerDialect.Instance,
            Options.Policy == GoalPolicy.Queued ? ServerPolicy.Queued : ServerPolicy.Concurrent,
            handlers,
            wire,
            Log);
        wire.Log = Engine.Log;
    }

    /// <summary>The action's name.</summary>
    public string ActionName { get; }

    /// <summary>The ROS 2 action type advertised.</summary>
    public string ActionType { get; }

    /// <summary>How this server behaves.</summary>
    public ActionServerOptions Options { get; }

    /// <summary>Goals received and not yet ended.</summary>
    public int ActiveGoals => Engine.ActiveGoals;

    internal LogSink Log { get; }

    /// <summary>A copy of <paramref name="feedback"/> as it is now (through the socket's serializer), for the owner to send later.</summary>
    internal TFeedback Snapshot(TFeedback feedback) => MessageCopy.Of(socket, feedback);

    /// <summary>The owner of this server's goals.</summary>
    internal ServerCore<ActionStatus, GoalEvent> Engine { get; }

    /// <summary>Advertises the action; goals arrive from then on.</summary>
    /// <exception cref="ObjectDisposedException">The server was stopped; its owner loop has ended, so a new server must take over.</exception>
    public void Start()
    {
        if (Volatile.Read(ref stopped) == 1)
        {
            // A stopped server's owner loop has ended: a Start then would advertise an action nobody serves.
            throw new ObjectDisposedException(GetType().Name, $"The action server of {ActionName} was stopped; create a new one to serve the action again.");
        }

        if (Interlocked.Exchange(ref started, 1) == 0)
        {
            socket.ConnectionLost += OnConnectionLost;
            socket.AdvertiseAction<TGoal>(ActionName, ActionType, OnGoal, OnCancel);
        }
    }

    /// <summary>
    /// Advertises the action and returns once the bridge has processed the advertisement, so a
    /// goal sent after this by any client finds the action.
    /// </summary>
    public async Task StartAsync(CancellationToken cancellationToken = default)
    {
        Start();
        await socket.PingAsync(cancellationToken: cancellationToken).ConfigureAwait(false);
    }

    /// <summary>Withdraws the action and ends every goal still under way (aborted, with the reason that the server stopped).</summary>
    public async Task StopAsync()
    {
        if (Interlocked.Exchange(ref stopped, 1) != 0)
        {
            await Engine.Completion.ConfigureAwait(false);
            return;
        }

        if (Interlocked.Exchange(ref started, 0) == 1)
        {
            socket.ConnectionLost -= OnConnectionLost;
            socket.UnadvertiseAction(ActionName);
        }

        await Engine.StopAsync("the action server stopped").ConfigureAwait(false);
    }

    /// <inheritdoc />
    public async ValueTask DisposeAsync() => await StopAsync().ConfigureAwait(false);

    private void OnGoal(ActionGoalReceived<TGoal> received)
    {
        var goal = new ServerGoal<ActionStatus, GoalEvent>(received.GoalId, 0, ActionServerDialect.Instance);
        _ = new GoalContext<TGoal, TFeedback, TResult>(Engine, Log, goal, received.Goal, Snapshot);
        Engine.Arrive(goal, () => Log.WarnRepeated("Ignored a goal whose id is already under way", $"Ignored goal {received.GoalId} of {ActionName}: a goal with that id is already under way."));
    }

    private void OnCancel(string goalId)
    {
        // An empty id would cancel every goal; the bridge always names one.
        if (string.IsNullOrEmpty(goalId))
        {
            Log.Debug($"Ignored a cancel without a goal id for {ActionName}.");
            return;
        }

        Engine.Cancel(goalId, 0);
    }

    /// <summary>
    /// The bridge aborts, at its clients, every goal of an advertiser whose connection broke, and
    /// will not take their results; so they end here too. The advertisement itself comes back
    /// with the connection, and new goals arrive as before.
    /// </summary>
    private void OnConnectionLost(object? sender, RosConnectionException lost) => Engine.ConnectionLost("the connection to rosbridge was lost");
}

namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using System.Diagnostics;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.MessageTypes.Rosapi;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// A ROS 2 action client over rosbridge's action operations. Any number of goals may be under
/// way at once; each is a <see cref="GoalHandle{TFeedback, TResult}"/>. Disposing it, as the
/// ROS 1 client, ends the goals still under way here (<see cref="ActionStatus.STATUS_ABORTED"/>,
/// "the action client was disposed"; the server is not told) and refuses new ones.
/// </summary>
/// <example>
/// <code>
/// var client = new ActionClient&lt;FibonacciGoal, FibonacciFeedback, FibonacciResult&gt;(socket, "/fibonacci");
/// var goal = await client.SendGoalAsync(new FibonacciGoal { order = 10 }, ct);
/// await foreach (var feedback in goal.ReadFeedbackAsync(ct)) { … }
/// var result = await goal.GetResultAsync(TimeSpan.FromSeconds(30), ct);
/// </code>
/// </example>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class ActionClient<TGoal, TFeedback, TResult> : IActionClient<TGoal, TFeedback, TResult>
    where TGoal : Message
    where TFeedback : Message
    where TResult : Message
{
    // rosapi's service that lists the actions in the ROS graph.
    private const string RosapiActionServers = "/rosapi/action_servers";

    // How often rosapi is asked again while the action is not listed: each call is a graph query
    // on rosapi's side and, on the real bridge, holds this connection's inbound thread meanwhile.
    private static readonly TimeSpan PollInterval = TimeSpan.FromMilliseconds(200);

    private static readonly TimeSpan LongestCall = TimeSpan.FromMilliseconds(int.MaxValue);

    private static readonly GoalIds Ids = new();
    private readonly RosSocket socket;

    // The owner of this client's goals: every decision about them is made on its loop.
    private readonly ClientEngine<ActionStatus, OutgoingGoal<TGoal>, TFeedback, TResult> engine;

    /// <summary>A client of the action <paramref name="actionName"/> on <paramref name="socket"/>.</summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action, for example <c>/fibonacci</c>.</param>
    /// <param name="actionType">
    /// The ROS 2 action type; by default derived from <typeparamref name="TGoal"/>'s name
    /// (<c>pkg/action/FooGoal</c> → <c>pkg/action/Foo</c>).
    /// </param>
    public ActionClient(RosSocket socket, string actionName, string? actionType = null)
        : this(socket, actionName, actionType, null)
    {
    }

    /// <summary>As the public constructor, on the clock <paramref name="time"/> (tests pass a fake one).</summary>
    internal ActionClient(RosSocket socket, string actionName, string? actionType, TimeProvider? time)
    {
        this.socket = socket ?? throw new ArgumentNullException(nameof(socket));
        if (string.IsNullOrWhiteSpace(actionName))
        {
            throw new ArgumentException("An action name is required.", nameof(actionName));
        }

        ActionName = actionName;
        ActionType = actionType ?? ActionTypeNames.BaseOf<TGoal>();
        engine = new(ActionClientDialect.Instance, new ActionClientWire<TGoal, TFeedback, TResult>(socket, ActionName, ActionType), socket.LogSink, $"ROS 2 action client {ActionName}", time);
        engine.Start();
    }

    /// <summary>The action's name.</summary>
    public string ActionName { get; }

    /// <summary>The ROS 2 action type sent with each goal.</summary>
    public string ActionType { get; }

    /// <summary>Goals sent and not yet ended.</summary>
    public int ActiveGoals => engine.ActiveGoals;

    /// <summary>Refuses new goals; goals still under way end <see cref="ActionStatus.STATUS_ABORTED"/> (the server is not told).</summary>
    public void Dispose() => engine.Dispose();

    /// <inheritdoc />
    public ValueTask DisposeAsync()
    {
        Dispose();
        return default;
    }

    /// <summary>
    /// Waits for the connection, then up to <paramref name="timeout"/> for rosapi to list this
    /// action in <c>/rosapi/action_servers</c>, asking again every 200 ms. Needed because the
    /// real ROS 2 bridge never answers a goal to an action nobody serves.
    /// </summary>
    /// <remarks>
    /// rosapi lists every action some node has open — a server, or only a client (rosbridge's
    /// own, after a goal to a missing server; and an action once advertised through rosbridge
    /// stays listed after it is withdrawn). So <c>false</c> means no server; <c>true</c> means
    /// there probably is one: still bound the wait for a result.
    /// </remarks>
    /// <returns>Whether rosapi listed the action in time.</returns>
    /// <exception cref="RosapiUnavailableException">
    /// rosapi refused the call (no rosapi runs beside the bridge: the bridge answers that the
    /// service does not exist) or did not answer within <paramref name="timeout"/>: whether a
    /// server is up cannot be known.
    /// </exception>
    /// <exception cref="RosConnectionException">The connection cannot be opened or is closed.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="timeout"/> is negative (other than <see cref="Timeout.InfiniteTimeSpan"/>).</exception>
    public async Task<bool> WaitForServerAsync(TimeSpan timeout, CancellationToken cancellationToken = default)
    {
        if (timeout < TimeSpan.Zero && timeout != Timeout.InfiniteTimeSpan)
        {
            throw new ArgumentOutOfRangeException(nameof(timeout), timeout, "The timeout must not be negative.");
        }

        await socket.ConnectAsync(cancellationToken).ConfigureAwait(false);
        long deadline = timeout == Timeout.InfiniteTimeSpan || timeout > LongestCall
            ? long.MaxValue
            : Stopwatch.GetTimestamp() + (long)(timeout.TotalSeconds * Stopwatch.Frequency);
        // rosapi names actions fully qualified; rosbridge resolves a relative name against the root.
        string listed = ActionName.StartsWith("/", StringComparison.Ordinal) ? ActionName : "/" + ActionName;
        bool rosapiAnswered = false;
        while (true)
        {
            GetActionServersResponse response;
            try
            {
                response = await socket.CallServiceAsync<GetActionServersRequest, GetActionServersResponse>(
                    RosapiActionServers, new GetActionServersRequest(), Remaining(deadline), cancellationToken).ConfigureAwait(false);
            }
            catch (RosServiceException e)
            {
                throw new RosapiUnavailableException(ActionName, $"{RosapiActionServers} failed: {e.Error}", e);
            }
            catch (RosSerializationException e)
            {
                throw new RosapiUnavailableException(ActionName, $"the answer of {RosapiActionServers} is not a GetActionServers response: {e.Message}", e);
            }
            catch (RosTimeoutException e) when (!rosapiAnswered)
            {
                throw new RosapiUnavailableException(ActionName, $"{RosapiActionServers} did not answer within {timeout.TotalSeconds:0.###} s", e);
            }
            catch (RosTimeoutException)
            {
                // rosapi answered before, without the action; the last look ran out of time.
                return false;
            }

            rosapiAnswered = true;
            if ((response.action_servers ?? Array.Empty<string>()).Contains(listed, StringComparer.Ordinal))
            {
                return true;
            }

            TimeSpan left = Remaining(deadline);
            if (left <= TimeSpan.Zero)
            {
                return false;
            }

            await Task.Delay(left < PollInterval ? left : PollInterval, cancellationToken).ConfigureAwait(false);
        }
    }

    /// <inheritdoc />
    async Task<IGoalHandle<TFeedback, TResult>> IActionClient<TGoal, TFeedback, TResult>.SendGoalAsync(TGoal goal, CancellationToken cancellationToken) =>
        await SendGoalAsync(goal, cancellationToken).ConfigureAwait(false);

    /// <summary>Waits for the connection, then sends <paramref name="goal"/>.</summary>
    /// <exception cref="RosConnectionException">The connection cannot be opened or is closed.</exception>
    public Task<GoalHandle<TFeedback, TResult>> SendGoalAsync(TGoal goal, CancellationToken cancellationToken = default) =>
        SendGoalAsync(goal, null, cancellationToken);

    /// <summary>
    /// Waits for the connection, then sends <paramref name="goal"/>; <paramref name="onFeedback"/>
    /// sees each feedback in order, off the socket's receive loop.
    /// </summary>
    /// <exception cref="RosConnectionException">The connection cannot be opened or is closed.</exception>
    public async Task<GoalHandle<TFeedback, TResult>> SendGoalAsync(TGoal goal, Action<TFeedback>? onFeedback, CancellationToken cancellationToken = default)
    {
        await socket.ConnectAsync(cancellationToken).ConfigureAwait(false);
        return SendGoal(goal, onFeedback);
    }

    /// <summary>
    /// Sends <paramref name="goal"/> without waiting: if the connection is still opening, the goal
    /// leaves when it opens. The handle, with its id, exists at once, so the goal can be canceled
    /// before any feedback.
    /// </summary>
    /// <param name="goal">The goal.</param>
    /// <param name="onFeedback">Sees each feedback in order, off the socket's receive loop.</param>
    /// <param name="onResult">Sees the result, after the last feedback, before <see cref="GoalHandle{TFeedback, TResult}.Result"/> completes.</param>
    /// <param name="feedback">Whether to ask the server for feedback.</param>
    /// <param name="fragmentSize">The largest message the bridge should send whole; <c>null</c> for its default.</param>
    /// <param name="compression">The compression of messages to this client; <c>null</c> for none.</param>
    public GoalHandle<TFeedback, TResult> SendGoal(
        TGoal goal,
        Action<TFeedback>? onFeedback = null,
        Action<GoalResult<TResult>>? onResult = null,
        bool feedback = true,
        int? fragmentSize = null,
        string? compression = null)
    {
        if (goal is null)
        {
            throw new ArgumentNullException(nameof(goal));
        }

        if (engine.IsDisposed)
        {
            throw new ObjectDisposedException(GetType().Name);
        }

        // The id is chosen here, so the handle exists before any feedback can arrive for it.
        string id = $"send_action_goal:{ActionName}:{Ids.Next(engine.Time.GetUtcNow().UtcDateTime)}";
        var handle = new GoalHandle<TFeedback, TResult>(id, h => engine.CancelAsync(new CancelRequest(h.GoalId, null)));
        engine.Send(
            new(
                id,
                engine.Time.GetUtcNow().UtcDateTime,
                new OutgoingGoal<TGoal>(goal, feedback, fragmentSize == int.MaxValue ? null : fragmentSize, compression == "none" ? null : compression),
                new ActionClientGoal<TFeedback, TResult>(handle, onFeedback, onResult),
                new SerialQueue(socket.LogSink, $"goal {id}"),
                ActionStatus.STATUS_UNKNOWN),
            reconnecting: false);
        return handle;
    }

    // A service call's timeout becomes a CancelAfter, which takes at most int.MaxValue ms; a longer
    // wait is as good as one without end.
    private static TimeSpan Remaining(long deadline) =>
        deadline == long.MaxValue
            ? LongestCall
            : TimeSpan.FromSeconds(Math.Max(0, deadline - Stopwatch.GetTimestamp()) / (double)Stopwatch.Frequency);
}

namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using System.Collections.Concurrent;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// A ROS 2 action server over rosbridge (<c>advertise_action</c>). Goals run concurrently, each
/// in its own <see cref="GoalContext{TGoal, TFeedback, TResult}"/>.
/// </summary>
/// <remarks>
/// The execute delegate's outcome ends the goal: returning a result succeeds it — or, if a
/// cancel was asked for meanwhile, cancels it with that result as the partial one; throwing
/// <see cref="OperationCanceledException"/> after a cancel cancels it; any other exception aborts
/// it (status 6; the exception is logged, since rosbridge carries no error text from an
/// advertiser). A goal already ended through the context keeps its end.
/// </remarks>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class ActionServer<TGoal, TFeedback, TResult> : IAsyncDisposable
    where TGoal : Message
    where TFeedback : Message
    where TResult : Message, new()
{
    private readonly RosSocket socket;
    private readonly ConcurrentDictionary<string, GoalContext<TGoal, TFeedback, TResult>> goals = new(StringComparer.Ordinal);
    private readonly Func<GoalContext<TGoal, TFeedback, TResult>, Task<TResult>>? execute;
    private readonly Func<TGoal, string?>? validate;
    private readonly Action<GoalContext<TGoal, TFeedback, TResult>>? onGoal;
    private readonly Action<GoalContext<TGoal, TFeedback, TResult>>? onCancelRequested;
    private int started;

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
        : this(socket, actionName, actionType)
    {
        this.execute = execute ?? throw new ArgumentNullException(nameof(execute));
        this.validate = validate;
    }

    /// <summary>A server whose goals are driven by hand: the reference API's adapter decides each step.</summary>
    internal ActionServer(
        RosSocket socket,
        string actionName,
        string? actionType,
        Action<GoalContext<TGoal, TFeedback, TResult>> onGoal,
        Action<GoalContext<TGoal, TFeedback, TResult>> onCancelRequested)
        : this(socket, actionName, actionType)
    {
        this.onGoal = onGoal;
        this.onCancelRequested = onCancelRequested;
    }

    private ActionServer(RosSocket socket, string actionName, string? actionType)
    {
        this.socket = socket ?? throw new ArgumentNullException(nameof(socket));
        if (string.IsNullOrWhiteSpace(actionName))
        {
            throw new ArgumentException("An action name is required.", nameof(actionName));
        }

        ActionName = actionName;
        ActionType = actionType ?? ActionTypeNames.BaseOf<TGoal>();
    }

    /// <summary>The action's name.</summary>
    public string ActionName { get; }

    /// <summary>The ROS 2 action type advertised.</summary>
    public string ActionType { get; }

    /// <summary>Goals received and not yet ended.</summary>
    public int ActiveGoals => goals.Count;

    /// <summary>Advertises the action; goals arrive from then on.</summary>
    public void Start()
    {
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
    public Task StopAsync()
    {
        if (Interlocked.Exchange(ref started, 0) == 1)
        {
            socket.ConnectionLost -= OnConnectionLost;
            socket.UnadvertiseAction(ActionName);
        }

        foreach (GoalContext<TGoal, TFeedback, TResult> goal in goals.Values)
        {
            goal.End("the action server stopped");
        }

        return Task.CompletedTask;
    }

    /// <inheritdoc />
    public async ValueTask DisposeAsync() => await StopAsync().ConfigureAwait(false);

    private void OnGoal(ActionGoalReceived<TGoal> received)
    {
        var context = new GoalContext<TGoal, TFeedback, TResult>(socket, ActionName, received.GoalId, received.Goal, onCancelRequested);
        if (!goals.TryAdd(received.GoalId, context))
        {
            socket.LogSink.WarnRepeated("Ignored a goal whose id is already under way", $"Ignored goal {received.GoalId} of {ActionName}: a goal with that id is already under way.");
            return;
        }

        _ = context.Completion.ContinueWith(
            _ => goals.TryRemove(received.GoalId, out GoalContext<TGoal, TFeedback, TResult>? _),
            CancellationToken.None,
            TaskContinuationOptions.ExecuteSynchronously,
            TaskScheduler.Default);

        if (onGoal is not null)
        {
            onGoal(context);
            return;
        }

        string? refusal;
        try
        {
            refusal = validate?.Invoke(received.Goal);
        }
#pragma warning disable CA1031 // A validator that throws refuses the goal; the client must hear of it.
        catch (Exception e)
#pragma warning restore CA1031
        {
            refusal = "the goal could not be validated: " + e.Message;
        }

        if (refusal is not null)
        {
            context.SetRejected(refusal);
            return;
        }

        context.SetExecuting();
        _ = Task.Run(() => RunAsync(context));
    }

    private Task RunAsync(GoalContext<TGoal, TFeedback, TResult> context) =>
        GoalExecution.RunAsync(
            () => execute!(context),
            () => context.IsCancelRequested,
            result =>
            {
                if (context.Status == ActionStatus.STATUS_CANCELING)
                {
                    context.SetCanceled(result);
                }
                else if (context.Status == ActionStatus.STATUS_EXECUTING)
                {
                    context.SetSucceeded(result);
                }
            },
            () =>
            {
                if (context.Status == ActionStatus.STATUS_CANCELING)
                {
                    context.SetCanceled();
                }
                else
                {
                    context.End("the goal was stopped");
                }
            },
            e =>
            {
                socket.LogSink.Error($"Goal {context.GoalId} of {ActionName} failed.", e);
                context.SetAborted(null, e.Message);
            });

    /// <summary>
    /// The bridge aborts, at its clients, every goal of an advertiser whose connection broke, and
    /// will not take their results; so they end here too. The advertisement itself comes back
    /// with the connection, and new goals arrive as before.
    /// </summary>
    private void OnConnectionLost(object? sender, RosConnectionException lost)
    {
        foreach (GoalContext<TGoal, TFeedback, TResult> goal in goals.Values)
        {
            goal.End("the connection to rosbridge was lost");
        }
    }

    private void OnCancel(string goalId)
    {
        if (goals.TryGetValue(goalId, out GoalContext<TGoal, TFeedback, TResult>? context))
        {
            context.RequestCancel();
        }
        else
        {
            socket.LogSink.Debug($"Ignored a cancel for goal {goalId} of {ActionName}, which is not under way.");
        }
    }
}

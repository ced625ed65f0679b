namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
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
    private readonly Action<GoalContext<TGoal, TFeedback, TResult>, ActionStatus>? onCancelRequested;

    // The hand-driven handlers' queue: one at a time, in order, off the socket's receive loop.
    private readonly SerialQueue? handlers;

    // Guards the queued policy's current goal and waiting line; never held while calling user code.
    private readonly object gate = new();
    private readonly LinkedList<GoalContext<TGoal, TFeedback, TResult>> waiting = new();
    private GoalContext<TGoal, TFeedback, TResult>? current;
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
        : this(socket, actionName, options)
    {
        this.execute = execute ?? throw new ArgumentNullException(nameof(execute));
        this.validate = validate;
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
        : this(socket, actionName, options)
    {
        this.onGoal = onGoal ?? throw new ArgumentNullException(nameof(onGoal));
        this.onCancelRequested = onCancelRequested;
        handlers = new SerialQueue(socket.LogSink, $"action server {actionName}");
    }

    private ActionServer(RosSocket socket, string actionName, ActionServerOptions? options)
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
    }

    /// <summary>The action's name.</summary>
    public string ActionName { get; }

    /// <summary>The ROS 2 action type advertised.</summary>
    public string ActionType { get; }

    /// <summary>How this server behaves.</summary>
    public ActionServerOptions Options { get; }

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

        EndAll("the action server stopped");

        return Task.CompletedTask;
    }

    /// <inheritdoc />
    public async ValueTask DisposeAsync() => await StopAsync().ConfigureAwait(false);

    private void OnGoal(ActionGoalReceived<TGoal> received)
    {
        Action<GoalContext<TGoal, TFeedback, TResult>>? cancelHook = onCancelRequested is null
            ? null
            : goal => handlers!.Post(() => onCancelRequested(goal, ActionStatus.STATUS_CANCELING));
        var context = new GoalContext<TGoal, TFeedback, TResult>(socket, ActionName, received.GoalId, received.Goal, cancelHook);
        if (!goals.TryAdd(received.GoalId, context))
        {
            socket.LogSink.WarnRepeated("Ignored a goal whose id is already under way", $"Ignored goal {received.GoalId} of {ActionName}: a goal with that id is already under way.");
            return;
        }

        _ = context.Completion.ContinueWith(
            _ => OnEnded(context),
            CancellationToken.None,
            TaskContinuationOptions.ExecuteSynchronously,
            TaskScheduler.Default);

        if (Options.Policy == GoalPolicy.Queued)
        {
            lock (gate)
            {
                if (current is not null)
                {
                    waiting.AddLast(context);
                    return;
                }

                current = context;
            }
        }

        Hand(context);
    }

    private void OnEnded(GoalContext<TGoal, TFeedback, TResult> ended)
    {
        goals.TryRemove(ended.GoalId, out GoalContext<TGoal, TFeedback, TResult>? _);
        if (Options.Policy != GoalPolicy.Queued)
        {
            return;
        }

        GoalContext<TGoal, TFeedback, TResult>? next = null;
        lock (gate)
        {
            if (!ReferenceEquals(current, ended))
            {
                return;
            }

            current = null;
            while (waiting.Count > 0 && next is null)
            {
                GoalContext<TGoal, TFeedback, TResult> candidate = waiting.First!.Value;
                waiting.RemoveFirst();
                if (!candidate.Completion.IsCompleted)
                {
                    next = candidate;
                }
            }

            current = next;
        }

        if (next is not null)
        {
            Hand(next);
        }
    }

    /// <summary>Gives a goal to the user: the adapter's handler on the server's queue, or validation and the execute delegate.</summary>
    private void Hand(GoalContext<TGoal, TFeedback, TResult> context)
    {
        if (onGoal is not null)
        {
            handlers!.Post(() =>
            {
                if (context.Completion.IsCompleted)
                {
                    return;
                }

                // Canceled before anyone saw it: it ends canceled, as one canceled while waiting does.
                if (context.IsCancelRequested && context.Status == ActionStatus.STATUS_UNKNOWN)
                {
                    context.CancelBeforeStart();
                    return;
                }

                onGoal(context);
            });
            return;
        }

        string? refusal;
        try
        {
            refusal = validate?.Invoke(context.Goal);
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
    private void OnConnectionLost(object? sender, RosConnectionException lost) => EndAll("the connection to rosbridge was lost");

    private void EndAll(string reason)
    {
        // The waiting line goes first, so no goal is handed over while the others end.
        lock (gate)
        {
            waiting.Clear();
            current = null;
        }

        foreach (GoalContext<TGoal, TFeedback, TResult> goal in goals.Values)
        {
            goal.End(reason);
        }
    }

    private void OnCancel(string goalId)
    {
        if (goals.TryGetValue(goalId, out GoalContext<TGoal, TFeedback, TResult>? context))
        {
            bool wasWaiting;
            lock (gate)
            {
                wasWaiting = waiting.Remove(context);
            }

            // A goal still waiting for its turn was never the user's: it ends here, without a handler.
            if (wasWaiting)
            {
                context.CancelBeforeStart();
            }
            else
            {
                context.RequestCancel();
            }
        }
        else
        {
            socket.LogSink.Debug($"Ignored a cancel for goal {goalId} of {ActionName}, which is not under way.");
        }
    }
}

namespace RosSharp.RosBridgeClient.Actionlib;

using System.Threading;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.Actions.Ros2;
using RosSharp.RosBridgeClient.Actions.Core;

/// <summary>
/// The ROS 2 action client of ROS#'s API: subclass it, override the hooks, call
/// <see cref="SendGoal"/> and read <see cref="goalStatus"/> and <see cref="lastResultSuccess"/>.
/// It is a thin adapter over <see cref="ActionClient{TGoal, TFeedback, TResult}"/>: each goal
/// has its own id and state inside; <see cref="action"/> shows the latest goal only.
/// </summary>
/// <remarks>
/// The hooks run in order on the goal's own queue, never on the socket's receive loop.
/// Only the latest goal's handle updates the shared fields: messages of a goal replaced by a
/// newer <see cref="SendGoal"/> are ignored. <see cref="goalStatus"/> is the handle's
/// <see cref="GoalHandle{TFeedback, TResult}.Status"/> (executing from the first feedback,
/// canceling once a cancel was sent), then the result's.
/// </remarks>
/// <typeparam name="TAction">The action's messages together, for example <c>FibonacciAction</c>; its type name is the action type.</typeparam>
/// <typeparam name="TActionGoal">The goal as rosbridge carries it.</typeparam>
/// <typeparam name="TActionResult">The result as rosbridge carries it.</typeparam>
/// <typeparam name="TActionFeedback">The feedback as rosbridge carries it.</typeparam>
/// <typeparam name="TGoal">The goal message.</typeparam>
/// <typeparam name="TResult">The result message.</typeparam>
/// <typeparam name="TFeedback">The feedback message.</typeparam>
public abstract class ActionClient<TAction, TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback>
    where TAction : Action<TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback>
    where TActionGoal : ActionGoal<TGoal>, new()
    where TActionResult : ActionResult<TResult>, new()
    where TActionFeedback : ActionFeedback<TFeedback>, new()
    where TGoal : Message, new()
    where TResult : Message, new()
    where TFeedback : Message, new()
{
    // Guards which goal is current together with the shared fields it writes (goalStatus,
    // lastResultSuccess, lastResultError, action's envelopes): a goal's message reaches them only
    // while it is the latest, and a newer SendGoal cannot slip between that check and the write.
    private readonly object gate = new();
    private ActionClient<TGoal, TFeedback, TResult>? engine;

    // Written under the gate; read without it by the getters.
    private GoalHandle<TFeedback, TResult>? current;

#pragma warning disable CS8618 // ROS#'s subclasses assign these in their constructors.
    /// <summary>The action's name, for example <c>/fibonacci</c>.</summary>
    protected string actionName;

    /// <summary>The connection to rosbridge.</summary>
    protected RosSocket rosSocket;

    /// <summary>The latest goal, its feedback and its result.</summary>
    protected TAction action;
#pragma warning restore CS8618

    /// <summary>The status of the latest goal.</summary>
    public GoalStatus goalStatus = new();

    /// <summary>Whether the latest goal succeeded; reset when a goal is sent.</summary>
    public bool lastResultSuccess;

    /// <summary>Why the latest goal failed, when it did (the bridge's or the server's text); reset when a goal is sent.</summary>
    public string? lastResultError;

    /// <summary>The id of the latest goal, known as soon as it is sent.</summary>
    public string? GoalId => Volatile.Read(ref current)?.GoalId;

    /// <summary>Completes when the latest goal ends; <c>null</c> before the first <see cref="SendGoal"/>.</summary>
    public System.Threading.Tasks.Task<GoalResult<TResult>>? Result => Volatile.Read(ref current)?.Result;

    /// <summary>Sets the goal to send, as ROS# does.</summary>
    public abstract void SetActionGoal(TGoal goal, bool feedback = true, int fragmentSize = int.MaxValue, string compression = "none");

    /// <summary>The goal <see cref="SendGoal"/> sends.</summary>
    public abstract TActionGoal GetActionGoal();

    /// <summary>Prepares the client; <see cref="SendGoal"/> does it too when needed.</summary>
    public void Initialize()
    {
        if (Volatile.Read(ref engine) is null)
        {
            var created = new ActionClient<TGoal, TFeedback, TResult>(rosSocket, actionName, Message.GetRosMessageName<TAction>());
            if (Interlocked.CompareExchange(ref engine, created, null) is not null)
            {
                // Another thread prepared one first.
                created.Dispose();
            }
        }
    }

    /// <summary>
    /// Not in ROS#: waits up to <paramref name="timeout"/> for rosapi to list the action, as
    /// <see cref="ActionClient{TGoal, TFeedback, TResult}.WaitForServerAsync"/> does. The real
    /// ROS 2 bridge never answers a goal to an action nobody serves.
    /// </summary>
    /// <returns>Whether rosapi listed the action in time.</returns>
    /// <exception cref="RosapiUnavailableException">rosapi is not answering: whether a server is up cannot be known.</exception>
    public System.Threading.Tasks.Task<bool> WaitForServerAsync(System.TimeSpan timeout, CancellationToken cancellationToken = default)
    {
        Initialize();
        return Volatile.Read(ref engine)!.WaitForServerAsync(timeout, cancellationToken);
    }

    /// <summary>Stops following the latest goal (it is not canceled).</summary>
    public void Terminate() => Volatile.Write(ref current, null);

    /// <summary>
    /// Sends the goal from <see cref="GetActionGoal"/>. <see cref="lastResultSuccess"/> is reset
    /// before it leaves, so a fast result cannot be overwritten.
    /// </summary>
    public void SendGoal()
    {
        Initialize();
        ActionClient<TGoal, TFeedback, TResult> client = Volatile.Read(ref engine)!;
        TActionGoal goal = GetActionGoal();
        lock (gate)
        {
            // Held while the goal is sent: its callbacks take the gate too (WhileCurrent), so they
            // find the handle assigned and current.
            lastResultSuccess = false;
            lastResultError = null;
            goalStatus = new GoalStatus { status = (sbyte)ActionStatus.STATUS_UNKNOWN };
            GoalHandle<TFeedback, TResult>? handle = null;
            handle = client.SendGoal(
                goal.args,
                feedback => OnFeedback(() => handle, feedback),
                result => OnResult(() => handle, result),
                goal.feedback,
                goal.fragment_size,
                goal.compression);
            Volatile.Write(ref current, handle);
            goal.id = handle.GoalId;
            goal.action = actionName;
        }
    }

    /// <summary>Asks the server to cancel the latest goal; its result still arrives.</summary>
    public void CancelGoal()
    {
        if (Volatile.Read(ref current) is { } handle && !handle.Result.IsCompleted)
        {
            // The handle is canceling from now on; goalStatus shows what the handle says.
            Unawaited.Observe(handle.CancelAsync());
            if (WhileCurrent(() => handle, ReportStatus))
            {
                OnStatusUpdated();
            }
        }
    }

    /// <summary>Called when the status of the latest goal changes.</summary>
    protected abstract void OnStatusUpdated();

    /// <summary>Called for each feedback of the latest goal, after <c>action.action_feedback</c> was set.</summary>
    protected abstract void OnFeedbackReceived();

    /// <summary>Called when the latest goal ends, after <c>action.action_result</c>, <see cref="goalStatus"/> and <see cref="lastResultSuccess"/> were set.</summary>
    protected abstract void OnResultReceived();

    /// <summary>Runs <paramref name="write"/> under the gate if the goal <paramref name="goal"/> names is the current one; what it returns.</summary>
    private bool WhileCurrent(System.Func<GoalHandle<TFeedback, TResult>?> goal, System.Func<GoalHandle<TFeedback, TResult>, bool> write)
    {
        lock (gate)
        {
            return goal() is { } handle && ReferenceEquals(handle, current) && write(handle);
        }
    }

    /// <summary>Copies the handle's status to <see cref="goalStatus"/>; whether it changed. Under the gate.</summary>
    private bool ReportStatus(GoalHandle<TFeedback, TResult> handle)
    {
        ActionStatus status = handle.Status;
        if (goalStatus.status == (sbyte)status)
        {
            return false;
        }

        goalStatus = new GoalStatus { status = (sbyte)status };
        return true;
    }

    private void OnFeedback(System.Func<GoalHandle<TFeedback, TResult>?> goal, TFeedback feedback)
    {
        bool statusChanged = false;
        bool current = WhileCurrent(goal, handle =>
        {
            action.action_feedback = new TActionFeedback { id = handle.GoalId, action = actionName, values = feedback };
            statusChanged = ReportStatus(handle);
            return true;
        });
        if (current)
        {
            if (statusChanged)
            {
                OnStatusUpdated();
            }

            OnFeedbackReceived();
        }
    }

    private void OnResult(System.Func<GoalHandle<TFeedback, TResult>?> goal, GoalResult<TResult> result)
    {
        bool current = WhileCurrent(goal, handle =>
        {
            action.action_result = new TActionResult
            {
                id = handle.GoalId,
                action = actionName,
                values = result.Result ?? new TResult(),
                status = (sbyte)result.Status,
                result = result.Status != ActionStatus.STATUS_ABORTED,
            };
            lastResultError = result.Error;
            lastResultSuccess = result.Succeeded;

            // The handle takes the result's status right after this callback; the result is the same news.
            goalStatus = new GoalStatus { status = (sbyte)result.Status };
            return true;
        });
        if (current)
        {
            OnStatusUpdated();
            OnResultReceived();
        }
    }
}

namespace RosSharp.RosBridgeClient.Actionlib;

using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.Actions.Ros2;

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
    private readonly object gate = new();
    private ActionClient<TGoal, TFeedback, TResult>? engine;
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
    public string? GoalId
    {
        get
        {
            lock (gate)
            {
                return current?.GoalId;
            }
        }
    }

    /// <summary>Completes when the latest goal ends; <c>null</c> before the first <see cref="SendGoal"/>.</summary>
    public System.Threading.Tasks.Task<GoalResult<TResult>>? Result
    {
        get
        {
            lock (gate)
            {
                return current?.Result;
            }
        }
    }

    /// <summary>Sets the goal to send, as ROS# does.</summary>
    public abstract void SetActionGoal(TGoal goal, bool feedback = true, int fragmentSize = int.MaxValue, string compression = "none");

    /// <summary>The goal <see cref="SendGoal"/> sends.</summary>
    public abstract TActionGoal GetActionGoal();

    /// <summary>Prepares the client; <see cref="SendGoal"/> does it too when needed.</summary>
    public void Initialize()
    {
        lock (gate)
        {
            engine ??= new ActionClient<TGoal, TFeedback, TResult>(rosSocket, actionName, Message.GetRosMessageName<TAction>());
        }
    }

    /// <summary>
    /// Not in ROS#: waits up to <paramref name="timeout"/> for rosapi to list the action, as
    /// <see cref="ActionClient{TGoal, TFeedback, TResult}.WaitForServerAsync"/> does. The real
    /// ROS 2 bridge never answers a goal to an action nobody serves.
    /// </summary>
    /// <returns>Whether rosapi listed the action in time.</returns>
    /// <exception cref="RosapiUnavailableException">rosapi is not answering: whether a server is up cannot be known.</exception>
    public System.Threading.Tasks.Task<bool> WaitForServerAsync(System.TimeSpan timeout, System.Threading.CancellationToken cancellationToken = default)
    {
        Initialize();
        ActionClient<TGoal, TFeedback, TResult> client;
        lock (gate)
        {
            client = engine!;
        }

        return client.WaitForServerAsync(timeout, cancellationToken);
    }

    /// <summary>Stops following the latest goal (it is not canceled).</summary>
    public void Terminate()
    {
        lock (gate)
        {
            current = null;
        }
    }

    /// <summary>
    /// Sends the goal from <see cref="GetActionGoal"/>. <see cref="lastResultSuccess"/> is reset
    /// before it leaves, so a fast result cannot be overwritten.
    /// </summary>
    public void SendGoal()
    {
        Initialize();
        TActionGoal goal = GetActionGoal();
        lastResultSuccess = false;
        lastResultError = null;
        goalStatus = new GoalStatus { status = (sbyte)ActionStatus.STATUS_UNKNOWN };
        lock (gate)
        {
            // The callbacks take the lock too, so they find the handle assigned and current.
            GoalHandle<TFeedback, TResult>? handle = null;
            handle = engine!.SendGoal(
                goal.args,
                feedback => OnFeedback(handle, feedback),
                result => OnResult(handle, result),
                goal.feedback,
                goal.fragment_size,
                goal.compression);
            current = handle;
            goal.id = handle.GoalId;
            goal.action = actionName;
        }
    }

    /// <summary>Asks the server to cancel the latest goal; its result still arrives.</summary>
    public void CancelGoal()
    {
        GoalHandle<TFeedback, TResult>? handle;
        lock (gate)
        {
            handle = current;
        }

        if (handle is not null && !handle.Result.IsCompleted)
        {
            _ = handle.CancelAsync();
            ReportStatus(handle);
        }
    }

    /// <summary>Called when the status of the latest goal changes.</summary>
    protected abstract void OnStatusUpdated();

    /// <summary>Called for each feedback of the latest goal, after <c>action.action_feedback</c> was set.</summary>
    protected abstract void OnFeedbackReceived();

    /// <summary>Called when the latest goal ends, after <c>action.action_result</c>, <see cref="goalStatus"/> and <see cref="lastResultSuccess"/> were set.</summary>
    protected abstract void OnResultReceived();

    private bool IsCurrent(GoalHandle<TFeedback, TResult>? handle)
    {
        lock (gate)
        {
            return handle is not null && ReferenceEquals(handle, current);
        }
    }

    /// <summary>Copies the handle's status to <see cref="goalStatus"/> and runs the hook, if it changed.</summary>
    private void ReportStatus(GoalHandle<TFeedback, TResult> handle)
    {
        ActionStatus status = handle.Status;
        if (goalStatus.status == (sbyte)status || !IsCurrent(handle))
        {
            return;
        }

        goalStatus = new GoalStatus { status = (sbyte)status };
        OnStatusUpdated();
    }

    private void OnFeedback(GoalHandle<TFeedback, TResult>? handle, TFeedback feedback)
    {
        if (!IsCurrent(handle))
        {
            return;
        }

        action.action_feedback = new TActionFeedback { id = handle!.GoalId, action = actionName, values = feedback };
        ReportStatus(handle);
        OnFeedbackReceived();
    }

    private void OnResult(GoalHandle<TFeedback, TResult>? handle, GoalResult<TResult> result)
    {
        if (!IsCurrent(handle))
        {
            return;
        }

        action.action_result = new TActionResult
        {
            id = handle!.GoalId,
            action = actionName,
            values = result.Result ?? new TResult(),
            status = (sbyte)result.Status,
            result = result.Status != ActionStatus.STATUS_ABORTED,
        };
        lastResultError = result.Error;
        lastResultSuccess = result.Succeeded;

        // The handle takes the result's status right after this callback; the result is the same news.
        goalStatus = new GoalStatus { status = (sbyte)result.Status };
        OnStatusUpdated();
        OnResultReceived();
    }
}

namespace RosSharp.RosBridgeClient.Actionlib;

using System.Threading;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.Actions.Ros2;
using RosSharp.RosBridgeClient.Actions.Core;

/// <summary>
/// The ROS 2 action server of ROS#'s API: subclass it, override the hooks, and move each goal
/// along with <see cref="SetExecuting"/>, <see cref="SetSucceeded"/>, <see cref="SetAborted"/> and
/// <see cref="SetCanceled"/>. A thin adapter over the hand-driven
/// <see cref="ActionServer{TGoal, TFeedback, TResult}"/> with <see cref="GoalPolicy.Queued"/>.
/// </summary>
/// <remarks>
/// <para>
/// The API shares one <see cref="action"/> object, so this server works on one goal at a time
/// (the engine's <see cref="GoalPolicy.Queued"/>): goals that arrive meanwhile wait their turn, in
/// order, and one canceled while waiting ends as canceled without reaching <see cref="OnGoalReceived"/>.
/// </para>
/// <para>
/// Hooks caused by the client (<see cref="OnGoalReceived"/>, <see cref="OnGoalCanceling"/>) run
/// one at a time on the engine's queue, never on the socket's receive loop, so they may block.
/// Hooks caused by a transition run on the thread that called it. The result is sent at the
/// terminal transition, exactly once, so a goal always ends at the client even if a hook
/// forgets <see cref="PublishResult"/>. A cancel that arrives before <see cref="SetExecuting"/>
/// reaches <see cref="OnGoalCanceling"/> right after <see cref="OnGoalExecuting"/>.
/// </para>
/// </remarks>
/// <typeparam name="TAction">The action's messages together; its type name is the action type.</typeparam>
/// <typeparam name="TActionGoal">The goal as rosbridge carries it.</typeparam>
/// <typeparam name="TActionResult">The result as rosbridge carries it.</typeparam>
/// <typeparam name="TActionFeedback">The feedback as rosbridge carries it.</typeparam>
/// <typeparam name="TGoal">The goal message.</typeparam>
/// <typeparam name="TResult">The result message.</typeparam>
/// <typeparam name="TFeedback">The feedback message.</typeparam>
public abstract class ActionServer<TAction, TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback>
    where TAction : Action<TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback>
    where TActionGoal : ActionGoal<TGoal>, new()
    where TActionResult : ActionResult<TResult>, new()
    where TActionFeedback : ActionFeedback<TFeedback>, new()
    where TGoal : Message, new()
    where TResult : Message, new()
    where TFeedback : Message, new()
{
    private ActionServer<TGoal, TFeedback, TResult>? engine;

    // The goal last handed over, which ROS#'s API calls current and shares in `action`.
    private volatile GoalContext<TGoal, TFeedback, TResult>? current;

#pragma warning disable CS8618 // ROS#'s subclasses assign these in their constructors.
    /// <summary>The action's name, for example <c>/fibonacci</c>.</summary>
    protected string actionName;

    /// <summary>The connection to rosbridge.</summary>
    protected RosSocket rosSocket;

    /// <summary>Where the server's own lines go, as ROS# takes it (<c>Console.WriteLine</c>, <c>Debug.Log</c>).</summary>
    protected Log log;

    /// <summary>The current goal, its feedback and its result.</summary>
    protected TAction action;
#pragma warning restore CS8618

    /// <summary>The id of the goal last handed to <see cref="OnGoalReceived"/>, if any; it stays until the next one is.</summary>
    public string? CurrentGoalId => current?.GoalId;

    /// <summary>Advertises the action; goals arrive from then on.</summary>
    public void Initialize()
    {
        if (Volatile.Read(ref engine) is not null)
        {
            return;
        }

        var options = new ActionServerOptions { Policy = GoalPolicy.Queued, ActionType = Message.GetRosMessageName<TAction>(), Log = log };
        var created = new ActionServer<TGoal, TFeedback, TResult>(rosSocket, actionName, OnGoalHandedOver, OnCancelRequested, options);

        // A second Initialize racing this one keeps the first server; the spare is never started.
        ServerSlot.Install(ref engine, created);
    }

    /// <summary>Withdraws the action; goals still under way end as aborted.</summary>
    public void Terminate() => ServerSlot.Terminate(ref engine);

    /// <summary>The status of the goal last handed to <see cref="OnGoalReceived"/> (its end, once it ended), or <see cref="ActionStatus.STATUS_NO_GOAL"/>.</summary>
    public ActionStatus GetStatus() => Current()?.Status ?? ActionStatus.STATUS_NO_GOAL;

    /// <summary>
    /// Kept for ROS#'s API. rosbridge carries a ROS 2 goal's status with its feedback and
    /// result, so there is nothing else to publish.
    /// </summary>
    public void PublishStatus()
    {
    }

    /// <summary>Sends <c>action.action_feedback.values</c> for the current goal.</summary>
    public void PublishFeedback() => Current()?.PublishFeedback(action.action_feedback.values);

    /// <summary>
    /// Kept for ROS#'s API: the result is sent at the terminal transition (Set…), from
    /// <c>action.action_result.values</c> as it is then, so this adds nothing.
    /// </summary>
    public void PublishResult()
    {
        if (Current() is { } goal && !goal.Completion.IsCompleted)
        {
            log?.Invoke($"{actionName}: the result of goal {goal.GoalId} is sent when the goal ends (SetSucceeded, SetAborted, SetCanceled).");
        }
    }

    /// <summary>
    /// Moves the current goal to <paramref name="status"/> if the state machine allows it,
    /// without running hooks; the same status again changes nothing.
    /// </summary>
    protected void UpdateAndPublishStatus(ActionStatus status)
    {
        if (Current() is not { } goal || goal.Status == status)
        {
            return;
        }

        _ = status switch
        {
            ActionStatus.STATUS_EXECUTING => goal.SetExecuting(),
            ActionStatus.STATUS_SUCCEEDED => goal.SetSucceeded(action.action_result.values),
            ActionStatus.STATUS_ABORTED => Abort(goal, null),
            ActionStatus.STATUS_CANCELED => goal.SetCanceled(action.action_result.values),
            _ => Refuse(goal, status),
        };
    }

    /// <summary>Accepts the current goal and starts it; then <see cref="OnGoalExecuting"/> runs.</summary>
    protected void SetExecuting()
    {
        if (Current() is { } goal && goal.SetExecuting())
        {
            OnGoalExecuting();
        }
    }

    /// <summary>Ends the current goal as succeeded with <c>action.action_result.values</c>; then <see cref="OnGoalSucceeded"/> runs.</summary>
    protected void SetSucceeded()
    {
        if (Current() is { } goal && goal.SetSucceeded(action.action_result.values))
        {
            OnGoalSucceeded();
        }
    }

    /// <summary>
    /// Ends the current goal as aborted; then <see cref="OnGoalAborted"/> runs. After
    /// <see cref="SetExecuting"/> the client receives <c>action.action_result.values</c> as the
    /// partial result; before it this refuses the goal, which the client sees aborted without a
    /// result. <paramref name="reason"/> is logged: rosbridge carries no text from an advertiser.
    /// </summary>
    protected void SetAborted(string reason = "")
    {
        if (Current() is { } goal && Abort(goal, reason))
        {
            OnGoalAborted();
        }
    }

    /// <summary>Ends the current, canceling goal as canceled with <c>action.action_result.values</c>; then <see cref="OnGoalCanceled"/> runs.</summary>
    protected void SetCanceled()
    {
        if (Current() is { } goal && goal.SetCanceled(action.action_result.values))
        {
            OnGoalCanceled();
        }
    }

    /// <summary>A goal has arrived in <c>action.action_goal</c>: validate it, then call <see cref="SetExecuting"/> or <see cref="SetAborted"/>.</summary>
    protected abstract void OnGoalReceived();

    /// <summary>The goal is executing: start the work, off this thread.</summary>
    protected abstract void OnGoalExecuting();

    /// <summary>The client asked to cancel: stop the work, which then calls <see cref="SetCanceled"/> (or ends otherwise).</summary>
    protected abstract void OnGoalCanceling();

    /// <summary>The goal succeeded and its result was sent.</summary>
    protected abstract void OnGoalSucceeded();

    /// <summary>The goal was aborted and its result was sent.</summary>
    protected abstract void OnGoalAborted();

    /// <summary>The goal was canceled and its result was sent.</summary>
    protected abstract void OnGoalCanceled();

    private GoalContext<TGoal, TFeedback, TResult>? Current() => current;

    private bool Abort(GoalContext<TGoal, TFeedback, TResult> goal, string? reason) =>
        goal.Status == ActionStatus.STATUS_UNKNOWN
            ? goal.SetRejected(string.IsNullOrEmpty(reason) ? $"{actionName} refused the goal" : reason!)
            : goal.SetAborted(action.action_result.values, reason);

    private bool Refuse(GoalContext<TGoal, TFeedback, TResult> goal, ActionStatus status)
    {
        string line = $"{actionName}: goal {goal.GoalId} cannot be moved from {goal.Status} to {status}.";
        if (log is null)
        {
            rosSocket.LogSink.Warn(line);
        }
        else
        {
            log(line);
        }

        return false;
    }

    // On the engine's queue, when the goal's turn has come.
    private void OnGoalHandedOver(GoalContext<TGoal, TFeedback, TResult> goal)
    {
        current = goal;

        // Fresh envelopes keep the previous goal's feedback and result from leaking into this one.
        action.action_goal = new TActionGoal { id = goal.GoalId, action = actionName, args = goal.Goal };
        action.action_feedback = new TActionFeedback { id = goal.GoalId, action = actionName };
        action.action_result = new TActionResult { id = goal.GoalId, action = actionName };
        OnGoalReceived();
    }

    // On the engine's queue, in order with the hand-overs.
    private void OnCancelRequested(GoalContext<TGoal, TFeedback, TResult> goal, ActionStatus reached)
    {
        if (ReferenceEquals(goal, Current()))
        {
            OnGoalCanceling();
        }
    }
}

namespace RosSharp.RosBridgeClient.Actionlib;

using System;
using System.Threading;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.Std;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.Actions.Core;

/// <summary>
/// ROS#'s actionlib server, for porting ROS# code: subclass it for one action, set
/// <see cref="actionName"/>, <see cref="rosSocket"/>, <see cref="log"/> and <see cref="action"/>
/// in the constructor, override the hooks, and drive each goal with <see cref="SetAccepted"/>,
/// <see cref="SetSucceeded"/> and the other transitions. It is a thin adapter over
/// <see cref="ActionServer{TGoal, TFeedback, TResult}"/> with the SimpleActionServer policy: one
/// goal at a time; a newer goal preempts the current one and replaces one still waiting.
/// </summary>
/// <remarks>
/// <para>
/// Each transition follows actionlib's state machine; one it does not allow is refused, logged
/// and changes nothing. After a legal one, the hook of the state reached runs at once, on the
/// caller's thread: active → <see cref="OnGoalActive"/>, preempting → <see cref="OnGoalPreempting"/>,
/// recalling → <see cref="OnGoalRecalling"/>, rejected → <see cref="OnGoalRejected"/>, succeeded →
/// <see cref="OnGoalSucceeded"/>, aborted → <see cref="OnGoalAborted"/>, preempted or recalled →
/// <see cref="OnGoalCanceled"/>. The result — <c>action.action_result.result</c>, with the
/// terminal status and the goal's id — is published at the terminal transition, exactly once;
/// a later <see cref="PublishResult"/> changes nothing.
/// </para>
/// <para>
/// Hooks caused from outside — <see cref="OnGoalReceived"/> for a goal handed over, and the
/// preempting or recalling hook for a cancel — run one at a time on the server's own queue, never
/// on the socket's receive loop, and no lock is held meanwhile: a hook may block (waiting for a
/// worker thread, say) while that worker calls <see cref="SetCanceled"/>. A goal canceled while
/// it still waits for its turn ends recalled without reaching <see cref="OnGoalReceived"/>.
/// </para>
/// </remarks>
/// <typeparam name="TAction">The action's messages together (<c>FibonacciAction</c>).</typeparam>
/// <typeparam name="TActionGoal">The goal envelope.</typeparam>
/// <typeparam name="TActionResult">The result envelope.</typeparam>
/// <typeparam name="TActionFeedback">The feedback envelope.</typeparam>
/// <typeparam name="TGoal">The goal.</typeparam>
/// <typeparam name="TResult">The result.</typeparam>
/// <typeparam name="TFeedback">The feedback.</typeparam>
public abstract class ActionServer<TAction, TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback>
    where TAction : MessageTypes.Actionlib.Action<TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback>
    where TActionGoal : ActionGoal<TGoal>, new()
    where TActionResult : ActionResult<TResult>, new()
    where TActionFeedback : ActionFeedback<TFeedback>, new()
    where TGoal : Message, new()
    where TResult : Message, new()
    where TFeedback : Message, new()
{
    /// <summary>The action's name, for example <c>/fibonacci</c>; set it in the subclass's constructor.</summary>
    protected string actionName = "";

    /// <summary>The connection to rosbridge; set it in the subclass's constructor.</summary>
    protected RosSocket rosSocket = null!;

    /// <summary>
    /// A line logger for the subclass (ROS# passes <c>new Log(x =&gt; Console.WriteLine(x))</c>);
    /// once set, the server's own lines (refused transitions, failures) go there too instead of to
    /// the socket's log. It discards lines unless set.
    /// </summary>
    protected Log log = Silent;

    /// <summary>
    /// The action's messages: <c>action_goal</c> is the current goal when <see cref="OnGoalReceived"/>
    /// runs; fill <c>action_feedback.feedback</c> before <see cref="PublishFeedback"/> and
    /// <c>action_result.result</c> before the terminal transition. Set it in the subclass's constructor.
    /// </summary>
    protected TAction action = null!;

    /// <summary>The period, in seconds, at which the status array is published even when nothing changes; 0.2 (5 Hz) unless set before <see cref="Initialize"/>.</summary>
    protected float timeStep = 0.2f;

    private static readonly Log Silent = _ => { };
    private ActionServer<TGoal, TFeedback, TResult>? engine;
    private volatile GoalContext<TGoal, TFeedback, TResult>? current;

    /// <summary>Advertises the action's topics and starts taking goals.</summary>
    /// <exception cref="InvalidOperationException">The constructor left <see cref="rosSocket"/>, <see cref="actionName"/> or <see cref="action"/> unset.</exception>
    public void Initialize()
    {
        if (Volatile.Read(ref engine) is not null)
        {
            return;
        }

        if (rosSocket is null || string.IsNullOrWhiteSpace(actionName) || action is null)
        {
            throw new InvalidOperationException("Set rosSocket, actionName and action in the constructor before initializing the action server.");
        }

        var options = new ActionServerOptions
        {
            Policy = GoalPolicy.Simple,
            StatusPeriod = TimeSpan.FromSeconds(timeStep > 0 ? timeStep : 0.2),
            Log = log is null || log == Silent ? null : log,
        };
        var created = new ActionServer<TGoal, TFeedback, TResult>(rosSocket, actionName, OnHandedOver, OnCancelRequested, options);

        // A second Initialize racing this one keeps the first server; the spare is never started.
        ServerSlot.Install(ref engine, created);
    }

    /// <summary>Stops taking goals; a goal under way ends (aborted, or rejected if never accepted) and the topics are withdrawn. No hooks run.</summary>
    public void Terminate() => ServerSlot.Terminate(ref engine);

    /// <summary>The status of the goal last handed to <see cref="OnGoalReceived"/>, or <see cref="ActionStatus.NO_GOAL"/>.</summary>
    public ActionStatus GetStatus() => current?.Status ?? ActionStatus.NO_GOAL;

    /// <summary>Publishes the status array now (it is also published on change, at most once per 50 ms, and every <see cref="timeStep"/>).</summary>
    public void PublishStatus() => Volatile.Read(ref engine)?.PublishStatus();

    /// <summary>Publishes <c>action.action_feedback.feedback</c> for the current goal, with its id and status; refused unless it is active or preempting.</summary>
    public void PublishFeedback()
    {
        GoalContext<TGoal, TFeedback, TResult>? goal = current;
        if (goal is null)
        {
            Warn($"{actionName}: feedback refused: there is no goal.");
            return;
        }

        goal.PublishFeedback(action.action_feedback.feedback);
    }

    /// <summary>
    /// Kept for ROS# code: the result is published at the terminal transition, exactly once, so
    /// this changes nothing. Before the goal ends it is refused and logged.
    /// </summary>
    public void PublishResult()
    {
        GoalContext<TGoal, TFeedback, TResult>? goal = current;
        if (goal is not null && !goal.Completion.IsCompleted)
        {
            Warn($"{actionName}: a result is published when goal {goal.GoalId.id} ends; call SetSucceeded, SetAborted or SetCanceled.");
        }
    }

    /// <summary>
    /// Moves the current goal to <paramref name="status"/> by the state machine, without running
    /// hooks (a terminal status publishes the result); if the goal is already there, only
    /// publishes the status. A status the machine cannot reach in one step is refused and logged.
    /// </summary>
    public void UpdateAndPublishStatus(ActionStatus status)
    {
        GoalContext<TGoal, TFeedback, TResult>? goal = current;
        if (goal is null)
        {
            Warn($"{actionName}: cannot set the status to {status}: there is no goal.");
            return;
        }

        if (goal.Status == status)
        {
            PublishStatus();
        }
        else
        {
            goal.MoveTo(status, action.action_result.result);
        }
    }

    /// <summary>Runs on the server's queue when a goal is handed over; <c>action.action_goal</c> holds it. Call <see cref="SetAccepted"/> or <see cref="SetRejected"/>.</summary>
    protected abstract void OnGoalReceived();

    /// <summary>Runs when the current goal, not yet accepted, is asked to cancel (pending → recalling).</summary>
    /// <param name="goalID">The goal's id.</param>
    protected abstract void OnGoalRecalling(GoalID goalID);

    /// <summary>Runs after <see cref="SetRejected"/>.</summary>
    protected abstract void OnGoalRejected();

    /// <summary>Runs after <see cref="SetAccepted"/> made the goal active: start the work here.</summary>
    protected abstract void OnGoalActive();

    /// <summary>Runs when the active goal is asked to cancel (by a client, or a newer goal): stop the work and call <see cref="SetCanceled"/>.</summary>
    protected abstract void OnGoalPreempting();

    /// <summary>Runs after <see cref="SetSucceeded"/>; the result has been published.</summary>
    protected abstract void OnGoalSucceeded();

    /// <summary>Runs after <see cref="SetAborted"/>; the result has been published.</summary>
    protected abstract void OnGoalAborted();

    /// <summary>Runs after <see cref="SetCanceled"/> (the goal is preempted or recalled); the result has been published.</summary>
    protected abstract void OnGoalCanceled();

    /// <summary>Accepts the current goal: pending → active (then <see cref="OnGoalActive"/>), or recalling → preempting (then <see cref="OnGoalPreempting"/>).</summary>
    protected void SetAccepted(string text = "") => Transition(GoalEvent.Accept, text, null);

    /// <summary>Rejects the current goal before accepting it (then <see cref="OnGoalRejected"/>).</summary>
    protected void SetRejected(string text = "") => Transition(GoalEvent.Reject, text, null);

    /// <summary>Ends the current goal as succeeded with <paramref name="result"/>, or <c>action.action_result.result</c> (then <see cref="OnGoalSucceeded"/>).</summary>
    protected void SetSucceeded(TResult? result = null, string text = "") => Transition(GoalEvent.Succeed, text, result);

    /// <summary>Ends the current goal as aborted with <paramref name="result"/>, or <c>action.action_result.result</c> (then <see cref="OnGoalAborted"/>).</summary>
    protected void SetAborted(TResult? result = null, string text = "") => Transition(GoalEvent.Abort, text, result);

    /// <summary>Ends the current goal as preempted or recalled with <paramref name="result"/>, or <c>action.action_result.result</c> (then <see cref="OnGoalCanceled"/>).</summary>
    protected void SetCanceled(TResult? result = null, string text = "") => Transition(GoalEvent.Canceled, text, result);

    // The subclass's log once set, else the socket's, as the engine's own lines go.
    private void Warn(string line)
    {
        if (log is null || log == Silent)
        {
            rosSocket.LogSink.Warn(line);
        }
        else
        {
            log(line);
        }
    }

    private void Transition(GoalEvent trigger, string text, TResult? result)
    {
        GoalContext<TGoal, TFeedback, TResult>? goal = current;
        if (goal is null)
        {
            Warn($"{actionName}: {trigger} refused: there is no goal.");
            return;
        }

        if (result is not null)
        {
            action.action_result.result = result;
        }

        // A rejected goal has no result of its own; the shared one may still hold the last goal's.
        TResult? sent = trigger == GoalEvent.Reject ? null : action.action_result.result;
        if (goal.Apply(trigger, sent, text, out ActionStatus reached))
        {
            RunHook(goal, reached);
        }
    }

    private void OnHandedOver(GoalContext<TGoal, TFeedback, TResult> goal)
    {
        // The previous goal has ended; fresh envelopes keep its feedback and result from leaking into this one.
        action.action_goal = new TActionGoal { header = new Header { stamp = goal.GoalId.stamp }, goal_id = goal.GoalId, goal = goal.Goal };
        action.action_feedback = new TActionFeedback();
        action.action_result = new TActionResult();
        current = goal;
        OnGoalReceived();
    }

    private void OnCancelRequested(GoalContext<TGoal, TFeedback, TResult> goal, ActionStatus reached)
    {
        if (goal == current)
        {
            RunHook(goal, reached);
        }
    }

    private void RunHook(GoalContext<TGoal, TFeedback, TResult> goal, ActionStatus reached)
    {
        switch (reached)
        {
            case ActionStatus.ACTIVE:
                OnGoalActive();
                break;
            case ActionStatus.PREEMPTING:
                OnGoalPreempting();
                break;
            case ActionStatus.RECALLING:
                OnGoalRecalling(goal.GoalId);
                break;
            case ActionStatus.REJECTED:
                OnGoalRejected();
                break;
            case ActionStatus.SUCCEEDED:
                OnGoalSucceeded();
                break;
            case ActionStatus.ABORTED:
                OnGoalAborted();
                break;
            case ActionStatus.PREEMPTED or ActionStatus.RECALLED:
                OnGoalCanceled();
                break;
        }
    }
}

namespace RosSharp.RosBridgeClient.Actionlib;

using System;
using System.Threading;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.Std;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.Actions.Core;

/// <summary>
/// ROS#'s actionlib client, for porting ROS# code: subclass it for one action, set
/// <see cref="actionName"/>, <see cref="rosSocket"/> and <see cref="action"/> in the constructor,
/// override <see cref="GetActionGoal"/> and the three hooks, then call <see cref="SendGoal"/> and
/// read <see cref="goalStatus"/>, <see cref="lastResultSuccess"/> and <c>action.action_feedback</c>
/// / <c>action.action_result</c>. It is a thin adapter over
/// <see cref="ActionClient{TGoal, TFeedback, TResult}"/>: each goal gets its own id, and only the
/// latest goal's messages reach the shared fields.
/// </summary>
/// <remarks>
/// The hooks run one at a time, off the socket's receive loop, after the fields they concern are
/// set: <see cref="OnFeedbackReceived"/> after <c>action.action_feedback</c>,
/// <see cref="OnResultReceived"/> after <c>action.action_result</c>, <see cref="lastResultSuccess"/>
/// and then <see cref="goalStatus"/> (so a poller that sees a terminal status finds the result in
/// place). A goal that ends without a result from the server — no server, a lost connection —
/// ends <see cref="GoalStatus.LOST"/> in <see cref="goalStatus"/> with the reason as its text, and
/// <see cref="OnStatusUpdated"/> runs.
/// </remarks>
/// <typeparam name="TAction">The action's messages together (<c>FibonacciAction</c>).</typeparam>
/// <typeparam name="TActionGoal">The goal envelope.</typeparam>
/// <typeparam name="TActionResult">The result envelope.</typeparam>
/// <typeparam name="TActionFeedback">The feedback envelope.</typeparam>
/// <typeparam name="TGoal">The goal.</typeparam>
/// <typeparam name="TResult">The result.</typeparam>
/// <typeparam name="TFeedback">The feedback.</typeparam>
public abstract class ActionClient<TAction, TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback>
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

    /// <summary>The action's messages: the goal to send, and the latest goal's feedback and result. Set it in the subclass's constructor.</summary>
    protected TAction action = null!;

    /// <summary>The latest goal's status: its id, where it stands and the server's text. Replaced, never changed in place.</summary>
    public GoalStatus goalStatus = new();

    /// <summary>Whether the latest goal ended <see cref="GoalStatus.SUCCEEDED"/>; <c>false</c> from the moment a goal is sent.</summary>
    public bool lastResultSuccess;

    // Guards which goal is current together with the shared fields it writes (goalStatus,
    // lastResultSuccess, action's envelopes): a goal's message reaches them only while it is the
    // latest, and a newer SendGoal cannot slip between that check and the write.
    private readonly object gate = new();
    private ActionClient<TGoal, TFeedback, TResult>? engine;

    // The latest goal: written under the gate, read without it by the getters.
    private GoalHandle<TFeedback, TResult>? current;

    /// <summary>The engine under this adapter, once initialized (tests wait on it for the server).</summary>
    internal ActionClient<TGoal, TFeedback, TResult>? Engine => Volatile.Read(ref engine);

    /// <summary>The id of the latest goal, known as soon as it is sent.</summary>
    public string? GoalId => Volatile.Read(ref current)?.GoalId;

    /// <summary>Completes when the latest goal ends (also LOST); <c>null</c> before the first <see cref="SendGoal"/>.</summary>
    public System.Threading.Tasks.Task<GoalResult<TResult>>? Result => Volatile.Read(ref current)?.Result;

    /// <summary>Starts listening on the action's topics. <see cref="SendGoal"/> does it too, if need be.</summary>
    /// <exception cref="InvalidOperationException">The constructor left <see cref="rosSocket"/>, <see cref="actionName"/> or <see cref="action"/> unset.</exception>
    public void Initialize()
    {
        if (Engine is not null)
        {
            return;
        }

        if (rosSocket is null || string.IsNullOrWhiteSpace(actionName) || action is null)
        {
            throw new InvalidOperationException("Set rosSocket, actionName and action in the constructor before using the action client.");
        }

        var created = new ActionClient<TGoal, TFeedback, TResult>(rosSocket, actionName);
        if (Interlocked.CompareExchange(ref engine, created, null) is not null)
        {
            // Another thread initialized first; this one never started.
            created.Dispose();
            return;
        }

        // Listening from now on, so the server is known by the time the first goal is sent.
        created.Start();
    }

    /// <summary>
    /// Not in ROS#: starts listening and waits up to <paramref name="timeout"/> for the server's
    /// status array, as <see cref="ActionClient{TGoal, TFeedback, TResult}.WaitForServerAsync"/> does.
    /// </summary>
    /// <returns>Whether the server was heard from in time.</returns>
    /// <exception cref="RosConnectionException">The connection cannot be opened or is closed.</exception>
    public System.Threading.Tasks.Task<bool> WaitForServerAsync(System.TimeSpan timeout, CancellationToken cancellationToken = default)
    {
        Initialize();
        ActionClient<TGoal, TFeedback, TResult> client = Engine ?? throw new InvalidOperationException("The action client was terminated.");
        return client.WaitForServerAsync(timeout, cancellationToken);
    }

    /// <summary>Stops listening; a goal under way ends <see cref="GoalStatus.LOST"/>. The socket stays open.</summary>
    public void Terminate() => Interlocked.Exchange(ref engine, null)?.Dispose();

    /// <summary>
    /// Sends the goal that <see cref="GetActionGoal"/> returns, under a new unique id (written
    /// back to its <c>goal_id</c>). <see cref="lastResultSuccess"/> and <see cref="goalStatus"/>
    /// are reset first; from then on only this goal's messages reach the shared fields.
    /// </summary>
    /// <exception cref="RosConnectionException">The socket is closed.</exception>
    public void SendGoal()
    {
        Initialize();
        TActionGoal actionGoal = GetActionGoal();
        ActionClient<TGoal, TFeedback, TResult> client = Engine ?? throw new InvalidOperationException("The action client was terminated.");
        GoalHandle<TFeedback, TResult> handle;
        lock (gate)
        {
            // Held while the goal is sent: its callbacks take the gate too (WhileCurrent), so the
            // earliest of them finds its handle current, and no older goal's reach the fields meanwhile.
            lastResultSuccess = false;
            handle = client.SendGoal(actionGoal.goal, Observer());
            Volatile.Write(ref current, handle);
            Volatile.Write(ref goalStatus, new GoalStatus { goal_id = IdOf(handle), status = GoalStatus.PENDING });
        }

        actionGoal.goal_id = IdOf(handle);
        actionGoal.header = new Header { stamp = RosTime.From(handle.Stamp!.Value) };
    }

    /// <summary>Asks the server to cancel the latest goal (by its id). Nothing happens if no goal was sent.</summary>
    /// <exception cref="RosConnectionException">The socket is closed.</exception>
    public void CancelGoal()
    {
        if (Volatile.Read(ref current) is { } handle)
        {
            Unawaited.Observe(handle.CancelAsync());
        }
    }

    /// <summary>The goal to send; usually <c>action.action_goal</c> after setting its <c>goal</c>. Its <c>goal_id</c> is chosen by <see cref="SendGoal"/>.</summary>
    protected abstract TActionGoal GetActionGoal();

    /// <summary>Runs after <see cref="goalStatus"/> changed to a non-terminal status, or to <see cref="GoalStatus.LOST"/>.</summary>
    protected abstract void OnStatusUpdated();

    /// <summary>Runs after <c>action.action_feedback</c> was set to the latest goal's feedback.</summary>
    protected abstract void OnFeedbackReceived();

    /// <summary>Runs after <c>action.action_result</c>, <see cref="lastResultSuccess"/> and <see cref="goalStatus"/> were set to the latest goal's result.</summary>
    protected abstract void OnResultReceived();

    private static GoalID IdOf(GoalHandle<TFeedback, TResult> handle) =>
        new() { id = handle.GoalId, stamp = RosTime.From(handle.Stamp!.Value) };

    /// <summary>Runs <paramref name="write"/> under the gate if <paramref name="handle"/> is the current goal's; whether it ran.</summary>
    private bool WhileCurrent(GoalHandle<TFeedback, TResult> handle, System.Action write)
    {
        lock (gate)
        {
            if (!ReferenceEquals(handle, current))
            {
                return false;
            }

            write();
            return true;
        }
    }

    // Built on the public API: the observer sees each status, and each feedback and result in the envelope it travelled in.
    private GoalObserver<TFeedback, TResult> Observer() => new()
    {
        Status = (handle, status, text) =>
        {
            if (WhileCurrent(handle, () => Volatile.Write(ref goalStatus, new GoalStatus { goal_id = IdOf(handle), status = (byte)status, text = text })))
            {
                OnStatusUpdated();
            }
        },
        Feedback = (handle, message) =>
        {
            if (WhileCurrent(handle, () => action.action_feedback = new TActionFeedback { header = message.header, status = message.status, feedback = message.feedback }))
            {
                OnFeedbackReceived();
            }
        },
        Result = (handle, message, result) =>
        {
            bool current = WhileCurrent(handle, () =>
            {
                var status = new GoalStatus { goal_id = IdOf(handle), status = (byte)result.Status, text = result.StatusText ?? "" };
                if (message is not null)
                {
                    action.action_result = new TActionResult { header = message.header, status = status, result = message.result };
                    lastResultSuccess = result.Succeeded;
                }

                // Last: a poller that sees the goal ended must find its result already in place.
                Volatile.Write(ref goalStatus, status);
            });
            if (!current)
            {
                return;
            }

            if (message is not null)
            {
                OnResultReceived();
            }
            else
            {
                OnStatusUpdated();
            }
        },
    };
}

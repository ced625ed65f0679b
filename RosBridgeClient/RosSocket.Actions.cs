namespace RosSharp.RosBridgeClient;

using System;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

// ROS 2 actions through rosbridge's action operations, both as a client and as an advertiser.
public sealed partial class RosSocket
{
    /// <summary>The status code rosbridge and this socket use for an aborted ROS 2 goal (<c>action_msgs/GoalStatus.STATUS_ABORTED</c>).</summary>
    internal const int ActionStatusAborted = 6;

    private readonly Registry<SentGoal> sentGoals = new();
    private readonly Registry<ActionProvider> actions = new();

    /// <summary>Number of goals sent from here that have not ended; ended goals are removed at once.</summary>
    public int PendingActionGoals => sentGoals.Count;

    /// <summary>
    /// Sends a goal to a ROS 2 action (<c>send_action_goal</c>). The goal's id is chosen here and
    /// returned before anything is sent, so it can be canceled at once. Feedback and the result
    /// reach the callbacks in order, off the receive loop. If the connection ends first,
    /// <paramref name="onResult"/> receives status 6 (aborted), <c>result: false</c> and the reason.
    /// </summary>
    /// <returns>The goal's id, which <see cref="CancelActionGoal"/> takes.</returns>
    public string SendActionGoal<TGoal, TFeedback, TResult>(
        string action,
        string actionType,
        TGoal goal,
        Action<TFeedback>? onFeedback,
        Action<ActionResultReceived<TResult>> onResult,
        bool feedback = true,
        int? fragmentSize = null,
        string? compression = null,
        string? goalId = null)
        where TResult : class
    {
        RequireName(action, nameof(action));
        RequireName(actionType, nameof(actionType));
        if (onResult is null)
        {
            throw new ArgumentNullException(nameof(onResult));
        }

        string id = goalId ?? NextId("send_action_goal", action);
        var queue = new SerialQueue(log, $"goal {id}");
        // What the receive loop hands over is held until it has been read, not through the
        // callbacks: what they get owns its data.
        var sent = new SentGoal(
            action,
            values =>
            {
                values.Retain();
                queue.Post(() =>
                {
                    TFeedback read;
                    try
                    {
                        read = onFeedback is null ? default! : values.Deserialize<TFeedback>();
                    }
                    catch (RosSerializationException e)
                    {
                        // Refused as a publish that does not fit is: warned (rate-limited), not handed on.
                        log.WarnRepeated("Skipped a feedback that does not fit", $"Skipped a feedback of goal {id} on {action}: {e.Message.TrimEnd('.')}; the handler was not called.");
                        return;
                    }
                    finally
                    {
                        values.Release();
                    }

                    onFeedback?.Invoke(read);
                });
            },
            message =>
            {
                message.Retain();
                queue.Post(() =>
                {
                    ActionResultReceived<TResult> read;
                    try
                    {
                        read = ReadResult<TResult>(id, message);
                    }
                    finally
                    {
                        message.Release();
                    }

                    onResult(read);
                });
            },
            reason => queue.Post(() => onResult(new ActionResultReceived<TResult>(id, ActionStatusAborted, false, null, reason))));
        if (!sentGoals.TryAdd(id, sent))
        {
            throw new ArgumentException($"A goal with id '{id}' is already under way on this socket.", nameof(goalId));
        }

        try
        {
            byte[] request = serializer.Serialize(new ActionGoalRequest
            {
                id = id,
                action = action,
                action_type = actionType,
                args = goal,
                feedback = feedback,
                fragment_size = fragmentSize,
                compression = compression,
            });
            _ = SendRaw(request, track: false, wanted: () => sentGoals.Contains(id));
        }
        catch
        {
            sentGoals.Remove(id);
            throw;
        }

        return id;
    }

    /// <summary>Asks for a goal sent with <see cref="SendActionGoal"/> to be canceled. Its result still arrives, with the status it ended in.</summary>
    public void CancelActionGoal(string action, string goalId)
    {
        RequireName(action, nameof(action));
        RequireName(goalId, nameof(goalId));
        _ = Send(new ActionCancelRequest { id = goalId, action = action }, track: false);
    }

    /// <summary>
    /// Offers a ROS 2 action through the bridge (<c>advertise_action</c>). Goals and cancels reach
    /// the callbacks in arrival order, one at a time, off the receive loop: return quickly from
    /// <paramref name="onGoal"/> and do the work elsewhere, or cancels wait behind it. A goal whose
    /// <c>args</c> do not fit <typeparamref name="TGoal"/> is answered at once with status 6,
    /// <c>result: false</c> and no values (rosbridge's abort; the reason is logged).
    /// </summary>
    public void AdvertiseAction<TGoal>(string action, string actionType, Action<ActionGoalReceived<TGoal>> onGoal, Action<string> onCancel)
        where TGoal : class
    {
        RequireName(action, nameof(action));
        RequireName(actionType, nameof(actionType));
        if (onGoal is null || onCancel is null)
        {
            throw new ArgumentNullException(onGoal is null ? nameof(onGoal) : nameof(onCancel));
        }

        var queue = new SerialQueue(log, $"action {action}");
        var provider = new ActionProvider(
            actionType,
            message =>
            {
                // Held from the receive loop until AcceptGoal has read it.
                message.Retain();
                queue.Post(() => AcceptGoal(action, message, onGoal));
            },
            goalId => queue.Post(() => onCancel(goalId)));
        actions.Set(action, provider);
        Announce("advertise_action:" + action, new ActionAdvertisement { type = actionType, action = action });
    }

    /// <summary>Withdraws an action offered with <see cref="AdvertiseAction{TGoal}"/>.</summary>
    public void UnadvertiseAction(string action)
    {
        if (actions.TryRemove(action, out _))
        {
            Withdraw("advertise_action:" + action);
            _ = Send(new ActionUnadvertisement { action = action }, track: false);
        }
    }

    /// <summary>
    /// Sends feedback for a goal of an advertised action (<c>action_feedback</c>). Feedback is
    /// superseded by the next, so it counts against <see cref="RosSocketOptions.MaxQueuedPublishBytes"/>
    /// as a plain publish that never waits: when the queue is full, the oldest plain publishes and
    /// feedback make room, counted in <see cref="DroppedPublishes"/> and warned. An action server's
    /// loop sends it, and must not stall behind a slow connection.
    /// </summary>
    /// <exception cref="RosConnectionException">The socket is closed, or reconnecting with <see cref="PublishWhileReconnecting.Refuse"/>.</exception>
    /// <exception cref="RosSendQueueFullException">Reconnecting, with <see cref="ReconnectOptions.MaxQueuedPublishes"/> publishes queued already.</exception>
    public void SendActionFeedback<TFeedback>(string action, string goalId, TFeedback feedback) =>
        AddDroppable(Counted(new ActionFeedbackMessage { id = goalId, action = action, values = feedback }, out long size), size, TimeSpan.Zero);

    /// <summary>
    /// Ends a goal of an advertised action (<c>action_result</c>). rosbridge type-checks
    /// <c>values</c> and silently drops an answer whose <c>values</c> is not an object, leaving the
    /// goal open for ever at its caller, so <paramref name="result"/> must be a message or
    /// <c>null</c>. With <paramref name="succeeded"/> <c>false</c> rosbridge aborts the goal and
    /// ignores the values: its caller sees status 6 and an empty result. To abort with a partial
    /// result, send status 6 with <paramref name="succeeded"/> <c>true</c> and the result.
    /// </summary>
    /// <param name="action">The action.</param>
    /// <param name="goalId">The bridge's id of the goal.</param>
    /// <param name="result">The result message, or <c>null</c> for none (only with <paramref name="succeeded"/> <c>false</c>: rosbridge requires values with <c>true</c>).</param>
    /// <param name="status">The terminal <c>action_msgs/GoalStatus</c> code.</param>
    /// <param name="succeeded">rosbridge's <c>result</c> flag: <c>true</c> when a result is delivered (also for canceled and aborted goals); <c>false</c> aborts the goal without one.</param>
    /// <exception cref="ArgumentException"><paramref name="result"/> is a string (or another JSON scalar), or <c>null</c> with <paramref name="succeeded"/> <c>true</c>: rosbridge would drop either.</exception>
    public void SendActionResult(string action, string goalId, object? result, int status, bool succeeded)
    {
        RequireObjectValues(result, nameof(result));
        if (result is null && succeeded)
        {
            throw new ArgumentException("rosbridge requires a result object with result true (action_result.py reads values); it drops the answer otherwise, and the goal never ends. Pass the result, or false to abort without one.", nameof(result));
        }

        _ = Send(new ActionResultMessage { id = goalId, action = action, values = result, status = status, result = succeeded }, track: false);
    }

    /// <summary>
    /// rosbridge (<c>action_result</c>, <c>service_response</c>, both branches) type-checks an
    /// advertiser's <c>values</c> as a JSON object and drops the whole answer otherwise; refusing
    /// here turns a caller hung for ever into an exception at the line that caused it.
    /// </summary>
    private static void RequireObjectValues(object? values, string parameter)
    {
        if (values is null)
        {
            return;
        }

        Type type = values.GetType();
        if (values is string || type.IsPrimitive || type.IsEnum || values is decimal
            || (values is System.Collections.IEnumerable && values is not System.Collections.IDictionary))
        {
            throw new ArgumentException(
                $"rosbridge takes an advertiser's values only as an object (a message), not a {type.Name}: it drops the answer, and its caller waits for ever. Log an error text instead.",
                parameter);
        }
    }

    private static ActionResultReceived<TResult> ReadResult<TResult>(string id, IncomingMessage message)
        where TResult : class
    {
        if (UnknownStatus(message) is { } unknown)
        {
            // Taking an unknown code as the goal's end would leave a status no caller handles
            // (neither succeeded, canceled nor aborted) and no error; the goal did end, so abort it.
            return new ActionResultReceived<TResult>(id, ActionStatusAborted, false, null, $"the bridge ended the goal with status {unknown}, which is no action_msgs/GoalStatus code (0 to 6)");
        }

        int status = (int)(message.GetInt64("status") ?? 0);
        bool result = message.GetBoolean("result") ?? false;
        MessagePayload? values = message.GetPayload("values");
        if (values is null || values.Kind == FieldKind.Null)
        {
            // An advertiser may end a goal without values (roslibjs's setFailed always does, its
            // setSucceeded and setCanceled when given no result): that is not the bridge's refusal.
            return new ActionResultReceived<TResult>(id, status, result, null, NoReason(status, result));
        }

        if (values.Kind != FieldKind.Object)
        {
            // rosbridge sends an error text instead of a result when it refuses a goal.
            return new ActionResultReceived<TResult>(id, status, result, null, values.AsString() ?? values.GetRawText());
        }

        try
        {
            // An aborted goal (result: false) may still carry a partial result; keep it.
            TResult typed = values.Deserialize<TResult>();
            return new ActionResultReceived<TResult>(id, status, result, typed, result ? NoReason(status, result) : $"the goal failed with status {status}");
        }
        catch (RosSerializationException e)
        {
            return new ActionResultReceived<TResult>(id, ActionStatusAborted, false, null, "the result could not be read: " + e.Message);
        }
    }

    /// <summary>
    /// The <c>status</c> field as sent when it is present but not one of action_msgs/GoalStatus's
    /// codes 0 to 6 (an integer out of range, a fraction, a string); <c>null</c> when it is one,
    /// or missing, which reads as 0 (STATUS_UNKNOWN, rosbridge's status for a refused goal).
    /// </summary>
    private static string? UnknownStatus(IncomingMessage message)
    {
        if (message.KindOf("status") == FieldKind.Missing)
        {
            return null;
        }

        return message.GetInt64("status") is long code && code is >= 0 and <= 6
            ? null
            : message.GetPayload("status")!.GetRawText();
    }

    /// <summary>
    /// An aborted goal comes from rosbridge as status 6 with <c>result: true</c> and a result,
    /// never a reason (an advertiser's text cannot pass its type check); say so rather than nothing.
    /// </summary>
    private static string? NoReason(int status, bool result) =>
        result && status is 4 or 5 ? null : $"the goal ended with status {status} and no reason was given";

    private void AcceptGoal<TGoal>(string action, IncomingMessage message, Action<ActionGoalReceived<TGoal>> onGoal)
        where TGoal : class
    {
        string? id;
        TGoal goal;
        bool feedback;
        try
        {
            id = message.Id;
            if (id is null)
            {
                log.WarnRepeated("Skipped a goal without an id", $"Skipped a goal for {action} without an id.");
                return;
            }

            feedback = message.GetBoolean("feedback") ?? false;
            try
            {
                MessagePayload? args = message.GetPayload("args");
                goal = args is null || args.Kind == FieldKind.Null ? Activator.CreateInstance<TGoal>() : args.Deserialize<TGoal>();
            }
            catch (RosSerializationException e)
            {
                // rosbridge lets no error text through an advertiser's action_result: the reason stays
                // in this log, and the caller sees the goal aborted (status 6).
                log.Warn($"Aborted goal {id} of {action}: its args are not a goal: {e.Message}");
                SendActionResult(action, id, null, ActionStatusAborted, false);
                return;
            }
        }
        finally
        {
            // Read; onGoal gets only what owns its data.
            message.Release();
        }

        onGoal(new ActionGoalReceived<TGoal>(id, action, goal, feedback));
    }

    private void EndSentGoals(string reason) => sentGoals.RemoveAll(goal => goal.Lost(reason));
}

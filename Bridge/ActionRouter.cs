namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using RosSharp.Bridge.Types;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// ROS 2 actions as rosbridge relays them: a client advertises an action, other clients'
/// <c>send_action_goal</c>s reach it under the bridge's id <c>action_goal:&lt;action&gt;:&lt;n&gt;</c>,
/// and its <c>action_feedback</c> and <c>action_result</c> go back under the sender's own id. For an
/// action type the bridge has a definition for, goals, feedback and results are checked and
/// completed as rosbridge fills them (<see cref="TypeRegistry"/>).
/// </summary>
/// <remarks>
/// Where the Python rosbridge falls short, this does better:
/// <list type="bullet">
/// <item>A cancel is relayed while the goal runs: no read loop ever waits for a goal to finish.</item>
/// <item>A goal to an action nobody advertises (or of another type) ends at once with rosbridge's
/// error shape (status 0, <c>result: false</c>, the reason in <c>values</c>); rosbridge waits for ever.</item>
/// <item>An advertiser's answer rosbridge would drop for its types ends the goal aborted instead of
/// leaving it open (see <see cref="Result"/>).</item>
/// <item>Goals of a sender that disconnects are cancelled at the advertiser (<c>cancel_action_goal</c>).</item>
/// <item>Goals of an advertiser that disconnects or unadvertises end at once at the sender, with
/// status 6 (ABORTED), <c>result: false</c> and the reason in <c>values</c>.</item>
/// <item>Goal ids are scoped per connection: two clients using the same id never collide.</item>
/// </list>
/// In a ROS graph every action server also offers <c>&lt;action&gt;/_action/cancel_goal</c>
/// (roslibjs's <c>cancelAllGoals</c> calls it); this bridge answers that service for the actions
/// its clients advertise (see <see cref="CancelGoals"/>).
/// </remarks>
internal sealed class ActionRouter
{
    private const int StatusUnknown = 0;
    private const int StatusSucceeded = 4;
    private const int StatusCanceled = 5;
    private const int StatusAborted = 6;
    private const string CancelServiceSuffix = "/_action/cancel_goal";

    // action_msgs/srv/CancelGoal return codes.
    private const int CancelNone = 0;
    private const int CancelRejected = 1;
    private const int CancelUnknownGoal = 2;

    private readonly object gate = new();
    private readonly OfferRegistry advertisers = new("action");
    private readonly Dictionary<string, Goal> goals = new(StringComparer.Ordinal);
    private readonly Dictionary<(BridgeConnection Sender, string Id), Goal> goalsBySender = new();
    private readonly TypeRegistry types;
    private long nextGoal;

    public ActionRouter(TypeRegistry types)
    {
        this.types = types;
    }

    public void Advertise(BridgeConnection client, string action, string type)
    {
        // Actions through rosbridge are ROS 2's: the client speaks ROS 2, and so does the type's name.
        type = RosTypeName.Complete(client, type, RosTypeName.Kind.Action, onlyRos2Defines: true);
        RosTypeName.NoteRos2(client);

        // Parsed now, outside the lock, so no goal waits on the first parse of the type's definitions.
        types.Action(type);
        lock (gate)
        {
            advertisers.Add("advertise_action", client, action, type);
        }
    }

    public void Unadvertise(BridgeConnection client, string action)
    {
        lock (gate)
        {
            advertisers.Remove("unadvertise_action", client, action);
            AbortGoals(goal => goal.Advertiser == client && goal.Action == action, name => $"action {name} was withdrawn while the goal ran");
        }
    }

    /// <summary>The actions clients advertise now, for rosapi's <c>/rosapi/action_servers</c>.</summary>
    public string[] AdvertisedActions()
    {
        lock (gate)
        {
            return advertisers.Names.ToArray();
        }
    }

    public void SendGoal(BridgeConnection client, string action, string actionType, string? id, RawJson args, bool feedback)
    {
        actionType = RosTypeName.Complete(client, actionType, RosTypeName.Kind.Action, onlyRos2Defines: true);
        RosTypeName.NoteRos2(client);
        lock (gate)
        {
            if (!advertisers.TryGet(action, out OfferRegistry.Offer? advertiser))
            {
                Refuse(client, action, id, $"no client offers action {action}");
                return;
            }

            if (!RosTypeName.AreSame(advertiser.Type, actionType))
            {
                Refuse(client, action, id, $"action {action} has type {advertiser.Type}, not {actionType}");
                return;
            }

            if (id is not null && goalsBySender.ContainsKey((client, id)))
            {
                throw new OperationRefusedException($"send_action_goal: a goal with id '{id}' is already under way on this connection.");
            }

            ActionTypes? known = types.Action(actionType);
            if (known is not null)
            {
                try
                {
                    args = known.Goal.ConformArguments(args);
                }
                catch (ConformanceException e)
                {
                    // As rosbridge: the goal ends at once for its sender with the reason, which also hears a status error.
                    string reason = $"send_action_goal: {e.Message}; the goal was not passed on to the action.";
                    Refuse(client, action, id, reason);
                    throw new OperationRefusedException(reason);
                }
            }

            var goal = new Goal($"action_goal:{action}:{++nextGoal}", action, client, id, advertiser.Client, feedback, known);
            goals[goal.BridgeId] = goal;
            if (id is not null)
            {
                goalsBySender[(client, id)] = goal;
            }

            // The bridge always asks for feedback; whether it reaches the sender is its own choice.
            advertiser.Client.Send(new ActionGoalRequest { id = goal.BridgeId, action = action, action_type = actionType, args = args, feedback = true });
        }
    }

    public void Cancel(BridgeConnection client, string action, string id)
    {
        lock (gate)
        {
            if (!goalsBySender.TryGetValue((client, id), out Goal? goal) || goal.Action != action)
            {
                throw new OperationRefusedException(StatusLevel.Warning, $"cancel_action_goal: no goal '{id}' of action {action} is under way on this connection.");
            }

            goal.CancelRequested = true;
            goal.Advertiser.Send(new ActionCancelRequest { id = goal.BridgeId, action = action });
        }
    }

    /// <summary>
    /// Answers a call to an advertised action's <c>_action/cancel_goal</c> service as a ROS 2
    /// action server does: the goals it selects, whoever sent them, get a
    /// <c>cancel_action_goal</c> at their advertiser, and the caller gets
    /// <c>{return_code, goals_canceling}</c>. Goals relayed here have no ROS uuid a client could
    /// know, so a request naming one selects goals by its stamp alone.
    /// </summary>
    /// <returns><c>false</c> when <paramref name="service"/> is not the cancel service of an advertised action.</returns>
    public bool CancelGoals(BridgeConnection client, string service, string? id, RawJson args)
    {
        if (!service.EndsWith(CancelServiceSuffix, StringComparison.Ordinal))
        {
            return false;
        }

        string action = service[..^CancelServiceSuffix.Length];
        CancelGoalRequest request;
        try
        {
            request = CancelGoalRequest.Parse(args);
        }
        catch (FormatException e)
        {
            client.Send(new ServiceResponse { id = id, service = service, values = $"not a CancelGoal request: {e.Message}", result = false });
            return true;
        }

        lock (gate)
        {
            if (!advertisers.TryGet(action, out _))
            {
                return false;
            }

            Goal[] selected = goals.Values.Where(g => g.Action == action && request.Selects(g.Accepted)).ToArray();
            foreach (Goal goal in selected)
            {
                goal.CancelRequested = true;
                goal.Advertiser.Send(new ActionCancelRequest { id = goal.BridgeId, action = action });
            }

            int code = selected.Length > 0 ? CancelNone : request.NamesGoal ? CancelUnknownGoal : CancelRejected;
            var canceling = selected.Select(g => new
            {
                goal_id = new { uuid = g.Uuid },
                stamp = new { sec = g.Accepted.ToUnixTimeSeconds(), nanosec = (g.Accepted.Ticks % TimeSpan.TicksPerSecond) * 100 },
            }).ToArray();
            client.Send(new ServiceResponse { id = id, service = service, values = new { return_code = code, goals_canceling = canceling }, result = true });
        }

        return true;
    }

    /// <summary>
    /// An advertiser's <c>action_feedback</c>, <paramref name="values"/> as parsed in its frame:
    /// checked, completed and written straight into the frame its sender gets
    /// (<see cref="ActionFeedbackFrame"/>), outside the router's lock (it is the bulk of an
    /// action's traffic, and other connections' goals and results must not wait on it). One
    /// connection's operations are handled in order, so its feedback still reaches the sender
    /// before the result it sends after it.
    /// </summary>
    public void Feedback(BridgeConnection client, string action, string id, JsonElement values)
    {
        BridgeConnection? sender;
        string senderId;
        ActionTypes? known;
        lock (gate)
        {
            Goal goal = RunningAt(client, action, id, "action_feedback");
            sender = goal.FeedbackWanted ? goal.Sender : null;
            senderId = goal.SenderId ?? "";
            known = goal.Types;
        }

        byte[] frame;
        if (known is not null)
        {
            try
            {
                frame = known.Feedback.ConformFrame(values, (v, write) => ActionFeedbackFrame.Write(senderId, action, v, write));
            }
            catch (ConformanceException e)
            {
                throw new OperationRefusedException($"action_feedback: {e.Message}; the feedback was not passed on.");
            }
        }
        else if (sender is null)
        {
            return;
        }
        else
        {
            frame = ActionFeedbackFrame.Write(senderId, action, values, RelayedFrame.AsReceived);
        }

        sender?.SendFeedback(action, frame);
    }

    /// <summary>
    /// An advertiser's <c>action_result</c>, passed on as rosbridge's ROS 2 bridge delivers it:
    /// through rclpy, every end reaches the client as <c>result: true</c> with a result object —
    /// status 4 as sent, 5 if a cancel was asked for (rclpy refuses CANCELED from EXECUTING and
    /// then aborts the goal), any other status as 6 (its done callback aborts the goal), and
    /// <c>result: false</c> as status 6 with an empty result (<c>handle_abort</c>; the values are
    /// ignored). An answer rosbridge drops for its types — <c>values</c> not an object, or missing
    /// with <c>result: true</c> — leaves its goal open there for ever; here the goal ends aborted
    /// for the client in the same way, and the advertiser gets a <c>status</c> error naming the field.
    /// </summary>
    public void Result(BridgeConnection client, string action, string id, RawJson? values, string? valuesRefusal, int status, bool result)
    {
        lock (gate)
        {
            Goal goal = RunningAt(client, action, id, "action_result");
            Forget(goal);
            string? refusal = valuesRefusal
                ?? (result && values is null ? "action_result: the field 'values' is missing; with result true it must be the result object." : null);
            if (refusal is null && result && goal.Types is { } known)
            {
                try
                {
                    values = known.Result.Conform(values!);
                }
                catch (ConformanceException e)
                {
                    refusal = $"action_result: {e.Message}.";
                }
            }

            if (refusal is not null || !result)
            {
                Deliver(goal, StatusAborted, OperationReader.EmptyObject);
            }
            else
            {
                Deliver(goal, status == StatusSucceeded || (status == StatusCanceled && goal.CancelRequested) ? status : StatusAborted, values!);
            }

            if (refusal is not null)
            {
                throw new OperationRefusedException(
                    $"{refusal} rosbridge drops such an answer and the goal never ends for its client; this bridge ended goal '{id}' as aborted (status 6, empty result).");
            }
        }
    }

    public void Disconnected(BridgeConnection client)
    {
        lock (gate)
        {
            advertisers.RemoveAll(client);
            AbortGoals(goal => goal.Advertiser == client, name => $"the client offering action {name} disconnected while the goal ran");
            foreach (Goal goal in goals.Values.Where(g => g.Sender == client).ToArray())
            {
                // Nobody waits for this goal any more: stop the work. The advertiser's answer is absorbed.
                if (goal.SenderId is not null)
                {
                    goalsBySender.Remove((client, goal.SenderId));
                }

                goal.Sender = null;
                goal.Advertiser.Send(new ActionCancelRequest { id = goal.BridgeId, action = goal.Action });
            }
        }
    }

    private static void Deliver(Goal goal, int status, RawJson values) =>
        goal.Sender?.Send(new ActionResultMessage { id = goal.SenderId ?? "", action = goal.Action, values = values, status = status, result = true });

    private static void Refuse(BridgeConnection client, string action, string? id, string reason) =>
        client.Send(new ActionResultMessage { id = id ?? "", action = action, values = reason, status = StatusUnknown, result = false });

    private Goal RunningAt(BridgeConnection client, string action, string id, string op)
    {
        // Only the advertiser the goal was sent to may speak for it: ids are scoped to their connection.
        if (!goals.TryGetValue(id, out Goal? goal) || goal.Advertiser != client || goal.Action != action)
        {
            throw new OperationRefusedException(StatusLevel.Warning, $"{op}: no goal '{id}' of action {action} is running at this client.");
        }

        return goal;
    }

    private void AbortGoals(Func<Goal, bool> affected, Func<string, string> reason)
    {
        foreach (Goal goal in goals.Values.Where(affected).ToArray())
        {
            Forget(goal);
            goal.Sender?.Send(new ActionResultMessage { id = goal.SenderId ?? "", action = goal.Action, values = reason(goal.Action), status = StatusAborted, result = false });
        }
    }

    private void Forget(Goal goal)
    {
        goals.Remove(goal.BridgeId);
        if (goal.Sender is not null && goal.SenderId is not null)
        {
            goalsBySender.Remove((goal.Sender, goal.SenderId));
        }
    }

    private sealed class Goal
    {
        public Goal(string bridgeId, string action, BridgeConnection sender, string? senderId, BridgeConnection advertiser, bool feedbackWanted, ActionTypes? types)
        {
            Types = types;
            BridgeId = bridgeId;
            Action = action;
            Sender = sender;
            SenderId = senderId;
            Advertiser = advertiser;
            FeedbackWanted = feedbackWanted;
        }

        public string BridgeId { get; }

        public string Action { get; }

        /// <summary>The client that sent the goal, or <c>null</c> once it has disconnected.</summary>
        public BridgeConnection? Sender { get; set; }

        public string? SenderId { get; }

        public BridgeConnection Advertiser { get; }

        public bool FeedbackWanted { get; }

        /// <summary>The action type's goal, result and feedback, when the bridge has its definition.</summary>
        public ActionTypes? Types { get; }

        /// <summary>Whether a cancel was relayed for the goal: only then may it end canceled, as in rclpy's state machine.</summary>
        public bool CancelRequested { get; set; }

        /// <summary>When the bridge relayed the goal: its acceptance stamp for <c>_action/cancel_goal</c>.</summary>
        public DateTimeOffset Accepted { get; } = DateTimeOffset.UtcNow;

        /// <summary>The goal's uuid in answers of <c>_action/cancel_goal</c>; rosbridge's own goals have no other.</summary>
        public byte[] Uuid { get; } = Guid.NewGuid().ToByteArray();
    }
}

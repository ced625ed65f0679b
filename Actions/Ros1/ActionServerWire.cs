namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Collections.Generic;
using System.Linq;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.Std;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// The actionlib wire under a server core: the result, feedback and status topics. The core
/// calls it from its loop only, so the sequence numbers and publication ids need no lock.
/// </summary>
internal sealed class ActionServerWire<TResult, TFeedback> : IServerWire<ActionStatus, GoalEvent>, IStatusArrayWire<ActionStatus, GoalEvent>
    where TResult : Message, new()
    where TFeedback : Message, new()
{
    private readonly RosSocket socket;
    private readonly ActionlibTopics topics;
    private readonly TimeProvider time;
    private uint seq;
    private volatile string? statusPublication;
    private volatile string? feedbackPublication;
    private volatile string? resultPublication;

    public ActionServerWire(RosSocket socket, ActionlibTopics topics, TimeProvider time)
    {
        this.socket = socket;
        this.topics = topics;
        this.time = time;
    }

    /// <summary>Where this wire's failures are written (off the loop); set once the core exists.</summary>
    public Action<Action<LogSink>> Log { get; set; } = _ => { };

    // A status is stale by the next tick: while reconnecting, queuing it would only crowd out
    // results and feedback, which must not be lost.
    public bool CanPublishStatus => statusPublication is not null && socket.State != RosSocketState.Reconnecting;

    /// <summary>Advertises the three topics the server publishes on.</summary>
    public void Advertise()
    {
        // No queue_size: rosbridge's default publisher queue (100) keeps a burst of results;
        // a small one drops them, and a lost result leaves its client waiting.
        statusPublication = socket.Advertise(topics.Status, ActionlibTopics.StatusType);
        feedbackPublication = socket.Advertise(topics.Feedback, topics.FeedbackType);
        resultPublication = socket.Advertise(topics.Result, topics.ResultType);
    }

    /// <summary>Withdraws the topics; nothing is published after.</summary>
    public void Withdraw()
    {
        string?[] advertised = { statusPublication, feedbackPublication, resultPublication };
        statusPublication = feedbackPublication = resultPublication = null;
        ActionlibTopics.Withdraw(socket, Array.Empty<string?>(), advertised);
    }

    // Exempt from the publish bound: a result must not be dropped; status and feedback are superseded by the next one.
    public void PublishResult(ServerGoal<ActionStatus, GoalEvent> goal, ActionStatus status, object? result) =>
        TryPublish(
            resultPublication,
            new WireResult<TResult> { header = NextHeader(), status = StatusOf(goal, status), result = result as TResult ?? new TResult() },
            $"the result of goal {goal.Id}",
            exempt: true);

    // Never waits for room: this runs on the server's loop, and a wait there (up to the
    // socket's PublishWaitWhenFull) would hold every goal's cancel and result behind one feedback.
    // When the queue is full, the oldest queued publishes make room, counted and warned as for any
    // plain publish; actionlib's own feedback publisher drops from its queue the same way.
    public void PublishFeedback(ServerGoal<ActionStatus, GoalEvent> goal, ActionStatus status, object feedback) =>
        TryPublish(
            feedbackPublication,
            new WireFeedback<TFeedback> { header = NextHeader(), status = StatusOf(goal, status), feedback = (TFeedback)feedback },
            $"feedback of goal {goal.Id}");

    public void PublishStatus(IReadOnlyList<ServerGoal<ActionStatus, GoalEvent>> goals, IReadOnlyList<RememberedCancel> remembered)
    {
        GoalStatus[] list = goals.Select(g => StatusOf(g, g.State))
            .Concat(remembered.Select(r => new GoalStatus
            {
                // Listed as recalling, as actionlib lists a cancel for a goal it has not seen.
                goal_id = new GoalID { id = r.Id, stamp = ActionServerDialect.Stamp(r.Stamp) },
                status = GoalStatus.RECALLING,
                text = "canceled before it arrived",
            }))
            .ToArray();

        // Never waits for room: the next array supersedes this one.
        TryPublish(statusPublication, new GoalStatusArray { header = NextHeader(), status_list = list }, "the status");
    }

    private static GoalStatus StatusOf(ServerGoal<ActionStatus, GoalEvent> goal, ActionStatus status) => new()
    {
        goal_id = new GoalID { id = goal.Id, stamp = ActionServerDialect.Stamp(goal.Stamp) },
        status = (byte)status,
        text = goal.Text,
    };

    private Header NextHeader() => new() { seq = ++seq, stamp = ActionServerDialect.Now(time) };

    /// <summary>
    /// Publishes from the core's loop, which must never wait: a result goes out exempt from the
    /// socket's publish bound; anything else takes room from the oldest queued publishes when the
    /// queue is full (counted in <see cref="RosSocket.DroppedPublishes"/> and warned).
    /// </summary>
    private void TryPublish(string? publication, Message message, string what, bool exempt = false)
    {
        if (publication is null)
        {
            return;
        }

        try
        {
            if (exempt)
            {
                _ = socket.PublishExempt(publication, message, track: false);
            }
            else
            {
                socket.PublishWaitingAtMost(publication, message, TimeSpan.Zero);
            }
        }
        catch (RosConnectionException e)
        {
            Log(l => l.Debug($"{topics.ActionName}: {what} could not be published: {e.Message}"));
        }
        catch (RosSendQueueFullException e)
        {
            Log(l => l.Warn($"{topics.ActionName}: {what} could not be published: {e.Message}"));
        }
        catch (ArgumentException)
        {
            // Withdrawn by a stop meanwhile: nobody is listening for it any more.
        }
    }
}

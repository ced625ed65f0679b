namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// The actionlib wire under a ROS 1 client's engine: goals and cancels published on
/// <c>&lt;action&gt;/goal</c> and <c>/cancel</c>; status arrays, feedback and results heard on
/// the other three topics and posted to the engine in the order they arrived. It keeps no goal state.
/// </summary>
internal sealed class ActionClientWire<TGoal, TFeedback, TResult>
    : IClientWire<ActionStatus, WireGoal<TGoal>, WireFeedback<TFeedback>, WireResult<TResult>>
    where TGoal : Message, new()
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    private readonly RosSocket socket;
    private readonly ActionlibTopics topics;
    private readonly List<string> subscriptions = new();
    private ClientEngine<ActionStatus, WireGoal<TGoal>, WireFeedback<TFeedback>, WireResult<TResult>>? engine;
    private string? goalPublication;
    private string? cancelPublication;

    public ActionClientWire(RosSocket socket, ActionlibTopics topics)
    {
        this.socket = socket;
        this.topics = topics;
    }

    public int ConnectionNumber => socket.ConnectionNumber;

    public bool IsConnected => socket.State == RosSocketState.Connected;

    public void Start(ClientEngine<ActionStatus, WireGoal<TGoal>, WireFeedback<TFeedback>, WireResult<TResult>> owner)
    {
        engine = owner;

        // Subscriptions go out before the goal publisher, and the bridge handles one client's
        // operations in order: nothing the server answers can come before we listen. One queue
        // for the three topics: a goal's feedback, published before its result, reaches the
        // engine before it too, as the server sent them.
        var incoming = new SerialQueue(socket.LogSink, $"actionlib client {topics.ActionName}");
        subscriptions.Add(socket.Subscribe<GoalStatusArray>(topics.Status, ActionlibTopics.StatusType, OnStatus, incoming, queue_length: 0));
        subscriptions.Add(socket.Subscribe<WireFeedback<TFeedback>>(topics.Feedback, topics.FeedbackType, OnFeedback, incoming, queue_length: 0));
        subscriptions.Add(socket.Subscribe<WireResult<TResult>>(topics.Result, topics.ResultType, OnResult, incoming, queue_length: 0));
        // No queue_size: rosbridge's default publisher queue (100) keeps a burst of goals.
        goalPublication = socket.Advertise(topics.Goal, topics.GoalType);
        cancelPublication = socket.Advertise(topics.Cancel, ActionlibTopics.CancelType);

        // With reconnect on, a broken connection does not close the socket, but the goals' messages
        // in flight are gone: the engine ends them LOST and goes on with new goals.
        socket.ConnectionLost += OnConnectionLost;
        socket.StateChanged += OnStateChanged;
        _ = socket.Completion.ContinueWith(
            _ => owner.PostClosed(socket.CloseReason?.Message ?? "the connection to rosbridge was closed"),
            CancellationToken.None,
            TaskContinuationOptions.ExecuteSynchronously,
            TaskScheduler.Default);

        // The wait for the server starts once the connection is open; a goal sent before it opens
        // opens it, as a goal sent by a caller who never connected must.
        _ = socket.ConnectAsync().ContinueWith(
            t =>
            {
                if (t.Exception?.GetBaseException() is Exception e)
                {
                    owner.PostConnectFailed(e.Message);
                }
                else if (!t.IsCanceled)
                {
                    owner.PostConnected();
                }
            },
            CancellationToken.None,
            TaskContinuationOptions.ExecuteSynchronously,
            TaskScheduler.Default);
    }

    public string? Send(ClientGoal<ActionStatus, WireGoal<TGoal>, WireFeedback<TFeedback>, WireResult<TResult>> goal)
    {
        // A goal still queued when its connection breaks has ended LOST with every goal of that
        // connection; it must not go out on the next one, so the writer asks first. The
        // connection number catches a break whose ConnectionLost the engine has not heard yet.
        int connection = socket.ConnectionNumber;
        bool Wanted()
        {
            if (socket.ConnectionNumber != connection)
            {
                engine!.PostSendFailed(goal, "the connection to rosbridge was lost before the goal was sent");
                return false;
            }

            return !goal.Ended;
        }

        try
        {
            // Exempt from the publish bound: a goal must be neither dropped nor keep its caller waiting.
            _ = socket.PublishExempt(goalPublication!, goal.Payload, track: false, wanted: Wanted);
            return null;
        }
        catch (RosConnectionException e)
        {
            return e.Message;
        }
        catch (RosSendQueueFullException e)
        {
            return e.Message;
        }
        catch (ArgumentException)
        {
            // Disposed meanwhile, and the goal publisher withdrawn.
            return "the action client was disposed";
        }
    }

    public Task Cancel(CancelRequest request) =>
        socket.PublishExempt(cancelPublication!, new GoalID
        {
            id = request.GoalId ?? "",
            stamp = request.AtOrBefore is DateTime at ? RosTime.From(at) : new MessageTypes.Std.Time(),
        });

    public void Stop()
    {
        socket.ConnectionLost -= OnConnectionLost;
        socket.StateChanged -= OnStateChanged;
        ActionlibTopics.Withdraw(socket, subscriptions.ToArray(), new[] { goalPublication, cancelPublication });
        subscriptions.Clear();
    }

    private void OnStatus(GoalStatusArray array)
    {
        GoalStatus[] list = array.status_list ?? Array.Empty<GoalStatus>();
        var entries = new List<StatusEntry<ActionStatus>>(list.Length);
        foreach (GoalStatus status in list)
        {
            if (status?.goal_id?.id is { Length: > 0 } id)
            {
                entries.Add(new StatusEntry<ActionStatus>(id, (ActionStatus)status.status, status.text ?? ""));
            }
        }

        engine!.PostStatus(entries, socket.ConnectionNumber);
    }

    private void OnFeedback(WireFeedback<TFeedback> message)
    {
        if (message.status?.goal_id?.id is { Length: > 0 } id)
        {
            engine!.PostFeedback(id, (ActionStatus)message.status.status, message.status.text ?? "", message);
        }
    }

    private void OnResult(WireResult<TResult> message)
    {
        if (message.status?.goal_id?.id is { Length: > 0 } id)
        {
            engine!.PostResult(id, (ActionStatus)message.status.status, message.status.text ?? "", message);
        }
    }

    private void OnConnectionLost(object? sender, RosConnectionException lost) => engine!.PostConnectionLost(lost.Message, socket.ConnectionNumber);

    private void OnStateChanged(object? sender, RosSocketState state)
    {
        if (state == RosSocketState.Connected)
        {
            engine!.PostConnected();
        }
    }
}

namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// rosbridge's action operations under a ROS 2 client's engine: <c>send_action_goal</c> and
/// <c>cancel_action_goal</c> through the socket, whose <c>action_feedback</c> and
/// <c>action_result</c> (and the aborted result it makes of a drop) are posted to the engine.
/// </summary>
internal sealed class ActionClientWire<TGoal, TFeedback, TResult>
    : IClientWire<ActionStatus, OutgoingGoal<TGoal>, TFeedback, TResult>
    where TGoal : Message
    where TFeedback : Message
    where TResult : Message
{
    private readonly RosSocket socket;
    private readonly string actionName;
    private readonly string actionType;
    private ClientEngine<ActionStatus, OutgoingGoal<TGoal>, TFeedback, TResult>? engine;

    public ActionClientWire(RosSocket socket, string actionName, string actionType)
    {
        this.socket = socket;
        this.actionName = actionName;
        this.actionType = actionType;
    }

    public int ConnectionNumber => socket.ConnectionNumber;

    public bool IsConnected => socket.State == RosSocketState.Connected;

    // Nothing to listen to before a goal: the socket routes each goal's answers by its id.
    public void Start(ClientEngine<ActionStatus, OutgoingGoal<TGoal>, TFeedback, TResult> owner) => engine = owner;

    public string? Send(ClientGoal<ActionStatus, OutgoingGoal<TGoal>, TFeedback, TResult> goal)
    {
        ClientEngine<ActionStatus, OutgoingGoal<TGoal>, TFeedback, TResult> owner = engine!;
        string id = goal.Id;
        OutgoingGoal<TGoal> outgoing = goal.Payload;
        try
        {
            // The socket holds the goal until the connection opens, and ends it aborted if the
            // connection ends first.
            socket.SendActionGoal<TGoal, TFeedback, TResult>(
                actionName,
                actionType,
                outgoing.Goal,
                feedback => owner.PostFeedback(id, null, "", feedback),
                received =>
                {
                    (ActionStatus status, string error) = EndOf(received);
                    owner.PostResult(id, status, error, received.Values);
                },
                outgoing.Feedback,
                outgoing.FragmentSize,
                outgoing.Compression,
                id);
            return null;
        }
#pragma warning disable CA1031 // A goal that cannot be sent (a closed socket, an unserializable goal) ends aborted with why.
        catch (Exception e)
#pragma warning restore CA1031
        {
            return e.Message;
        }
    }

    public Task Cancel(CancelRequest request)
    {
        socket.CancelActionGoal(actionName, request.GoalId!);
        return Task.CompletedTask;
    }

    public void Stop()
    {
    }

    private static (ActionStatus, string) EndOf(ActionResultReceived<TResult> received)
    {
        var status = (ActionStatus)received.Status;
        if (!received.Result && !GoalTransitions.IsTerminal(status))
        {
            // rosbridge refuses a goal (no server, invalid goal, bridge error) with status 0.
            status = ActionStatus.STATUS_ABORTED;
        }

        return (status, received.Error ?? "");
    }
}

namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using System.Collections.Generic;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// The ROS 2 wire under a server core: rosbridge's <c>action_feedback</c> and <c>action_result</c>
/// operations. rosbridge carries a goal's status with its feedback and result, so there is no
/// status array.
/// </summary>
internal sealed class ActionServerWire<TResult, TFeedback> : IServerWire<ActionStatus, GoalEvent>
    where TResult : Message, new()
    where TFeedback : Message
{
    private readonly RosSocket socket;
    private readonly string actionName;

    public ActionServerWire(RosSocket socket, string actionName)
    {
        this.socket = socket;
        this.actionName = actionName;
    }

    /// <summary>Where this wire's failures are written (off the loop); set once the core exists.</summary>
    public Action<Action<LogSink>> Log { get; set; } = _ => { };

    public void PublishResult(ServerGoal<ActionStatus, GoalEvent> goal, ActionStatus status, object? result)
    {
        // rosbridge (action_result.py) aborts a goal answered result:false and drops its values; a
        // partial result travels only as result:true with status 6, which it also ends aborted. A
        // refused goal is aborted without one, as roslibjs's setFailed does.
        (object? values, bool succeeded) = status == ActionStatus.STATUS_ABORTED
            ? (result, result is not null)
            : (result ?? new TResult(), true);
        try
        {
            socket.SendActionResult(actionName, goal.Id, values, (int)status, succeeded);
        }
        catch (RosConnectionException e)
        {
            Log(l => l.Warn($"The result of goal {goal.Id} of {actionName} could not be sent: {e.Message}"));
        }
    }

    public void PublishFeedback(ServerGoal<ActionStatus, GoalEvent> goal, ActionStatus status, object feedback)
    {
        try
        {
            socket.SendActionFeedback(actionName, goal.Id, (TFeedback)feedback);
        }
        catch (RosConnectionException e)
        {
            Log(l => l.Debug($"Feedback of goal {goal.Id} of {actionName} could not be sent: {e.Message}"));
        }
        catch (RosSendQueueFullException e)
        {
            Log(l => l.Warn($"Feedback of goal {goal.Id} of {actionName} could not be sent: {e.Message}"));
        }
    }
}

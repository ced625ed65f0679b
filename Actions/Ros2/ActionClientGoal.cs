namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>What the engine tells one ROS 2 goal, on its own queue: its handle changes, then the caller's callbacks hear.</summary>
internal sealed class ActionClientGoal<TFeedback, TResult> : IClientGoalReceiver<ActionStatus, TFeedback, TResult>
    where TResult : class
{
    private readonly GoalHandle<TFeedback, TResult> handle;
    private readonly Action<TFeedback>? onFeedback;
    private readonly Action<GoalResult<TResult>>? onResult;

    public ActionClientGoal(GoalHandle<TFeedback, TResult> handle, Action<TFeedback>? onFeedback, Action<GoalResult<TResult>>? onResult)
    {
        this.handle = handle;
        this.onFeedback = onFeedback;
        this.onResult = onResult;
    }

    public void OnStatus(ActionStatus state, string text) => handle.SetStatus(state);

    public void OnFeedback(TFeedback message)
    {
        handle.AddFeedback(message);
        onFeedback?.Invoke(message);
    }

    public void OnEnd(ActionStatus state, string text, TResult? message)
    {
        var result = new GoalResult<TResult>(state, message, text.Length == 0 ? null : text);
        try
        {
            onResult?.Invoke(result);
        }
        finally
        {
            handle.Complete(result);
        }
    }
}

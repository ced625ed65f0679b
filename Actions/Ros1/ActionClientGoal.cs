namespace RosSharp.RosBridgeClient.Actions.Ros1;

using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>What the engine tells one ROS 1 goal, on its own queue: its handle changes, then the observer hears.</summary>
internal sealed class ActionClientGoal<TFeedback, TResult> : IClientGoalReceiver<ActionStatus, WireFeedback<TFeedback>, WireResult<TResult>>
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    private readonly GoalHandle<TFeedback, TResult> handle;
    private readonly GoalObserver<TFeedback, TResult> observer;

    public ActionClientGoal(GoalHandle<TFeedback, TResult> handle, GoalObserver<TFeedback, TResult> observer)
    {
        this.handle = handle;
        this.observer = observer;
    }

    public void OnStatus(ActionStatus state, string text)
    {
        handle.SetStatus(state, text);
        observer.Status?.Invoke(handle, state, text);
    }

    public void OnFeedback(WireFeedback<TFeedback> message)
    {
        handle.AddFeedback(message.feedback);
        observer.Feedback?.Invoke(handle, message);
    }

    public void OnEnd(ActionStatus state, string text, WireResult<TResult>? message)
    {
        var result = new GoalResult<TResult>(state, message?.result, text);
        try
        {
            observer.Result?.Invoke(handle, message, result);
        }
        finally
        {
            handle.Complete(result);
        }
    }
}

namespace RosSharp.RosBridgeClient.MessageTypes.Actionlib;

using RosSharp.RosBridgeClient;

/// <summary>The three messages of an actionlib action together, as ROS# shapes them.</summary>
public abstract class Action<TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback> : Message
    where TActionGoal : ActionGoal<TGoal>, new()
    where TActionResult : ActionResult<TResult>, new()
    where TActionFeedback : ActionFeedback<TFeedback>, new()
    where TGoal : Message, new()
    where TResult : Message, new()
    where TFeedback : Message, new()
{
    /// <summary>The goal.</summary>
    public TActionGoal action_goal { get; set; } = new TActionGoal();

    /// <summary>The result.</summary>
    public TActionResult action_result { get; set; } = new TActionResult();

    /// <summary>The feedback.</summary>
    public TActionFeedback action_feedback { get; set; } = new TActionFeedback();
}

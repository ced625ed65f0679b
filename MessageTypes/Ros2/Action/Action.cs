namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>The three messages of a ROS 2 action together, as ROS# shapes them.</summary>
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

    /// <summary>Creates the message with each field at its default.</summary>
    protected Action()
    {
    }

    /// <summary>Creates the message with the three messages given and the rest at their defaults, as ROS#'s base constructor does for its generated subclasses.</summary>
    protected Action(TActionGoal action_goal, TActionResult action_result, TActionFeedback action_feedback)
    {
        this.action_goal = action_goal;
        this.action_result = action_result;
        this.action_feedback = action_feedback;
    }
}

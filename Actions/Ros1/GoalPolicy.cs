namespace RosSharp.RosBridgeClient.Actions.Ros1;

/// <summary>How an <see cref="ActionServer{TGoal, TFeedback, TResult}"/> treats goals that arrive while others are under way.</summary>
public enum GoalPolicy
{
    /// <summary>actionlib's <c>ActionServer</c>: every goal is taken on at once, and they run side by side.</summary>
    Concurrent,

    /// <summary>
    /// actionlib's <c>SimpleActionServer</c>: one goal at a time. A newer goal preempts the one
    /// under way (which ends <c>PREEMPTED</c>) and replaces one still waiting (which ends
    /// <c>RECALLED</c>); a goal stamped earlier than the current or waiting one is recalled at once.
    /// </summary>
    Simple,
}

namespace RosSharp.RosBridgeClient.Actions.Ros1;

/// <summary>
/// What can happen to an actionlib goal on the server, named after actionlib's
/// <c>ServerGoalHandle</c> calls; <see cref="GoalContext{TGoal, TFeedback, TResult}.Apply"/> applies one, as actionlib's state machine allows.
/// </summary>
public enum GoalEvent
{
    /// <summary><c>setAccepted</c>: the server takes the goal on.</summary>
    Accept,

    /// <summary><c>setRejected</c>: the server refuses the goal before taking it on.</summary>
    Reject,

    /// <summary>A client's cancel request (<c>setCancelRequested</c>).</summary>
    CancelRequest,

    /// <summary><c>setCanceled</c>: the server confirms the cancel.</summary>
    Canceled,

    /// <summary><c>setSucceeded</c>.</summary>
    Succeed,

    /// <summary><c>setAborted</c>.</summary>
    Abort,
}

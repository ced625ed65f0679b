namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// What one goal's sender hears, for <see cref="ActionClient{TGoal, TFeedback, TResult}.SendGoal(TGoal, GoalObserver{TFeedback, TResult})"/>:
/// each new status, each feedback with its envelope as it travelled (header, and the goal's
/// <c>GoalStatus</c>), and the end — with the result's envelope when the server sent one. The
/// callbacks run in order, on the goal's own queue, never on the socket's receive loop, each after
/// the <see cref="GoalHandle{TFeedback, TResult}"/> shows what it reports.
/// </summary>
/// <remarks>ROS#'s action client shows these envelopes in <c>action.action_feedback</c> and <c>action.action_result</c>; its adapter here is built on this.</remarks>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class GoalObserver<TFeedback, TResult>
    where TFeedback : Message, new()
    where TResult : Message, new()
{
    /// <summary>Sees each new non-terminal status: the goal, the status and the server's text for it.</summary>
    public Action<GoalHandle<TFeedback, TResult>, ActionStatus, string>? Status { get; init; }

    /// <summary>Sees each feedback in the envelope it came in (<c>pkg/FooActionFeedback</c>: header, status, feedback).</summary>
    public Action<GoalHandle<TFeedback, TResult>, ActionFeedback<TFeedback>>? Feedback { get; init; }

    /// <summary>
    /// Sees the end, before <see cref="GoalHandle{TFeedback, TResult}.Result"/> completes: the
    /// result's envelope (<c>pkg/FooActionResult</c>) when the server sent one, <c>null</c> when the
    /// goal ended here (LOST, or RECALLED before it was sent), and the end as the handle reports it.
    /// </summary>
    public Action<GoalHandle<TFeedback, TResult>, ActionResult<TResult>?, GoalResult<TResult>>? Result { get; init; }
}

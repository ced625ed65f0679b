namespace RosSharp.RosBridgeClient.Actions;

/// <summary>A goal that the bridge forwards to an action this socket advertises (<c>send_action_goal</c>).</summary>
/// <typeparam name="TGoal">The goal type.</typeparam>
/// <param name="GoalId">The bridge's id of the goal; feedback, result and cancel carry it.</param>
/// <param name="Action">The action's name.</param>
/// <param name="Goal">The goal.</param>
/// <param name="FeedbackRequested">Whether the sender asked for feedback.</param>
public sealed record ActionGoalReceived<TGoal>(string GoalId, string Action, TGoal Goal, bool FeedbackRequested);

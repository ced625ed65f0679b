namespace RosSharp.RosBridgeClient.Actions;

/// <summary>
/// How a ROS 2 goal sent through this socket ended: an <c>action_result</c> from the bridge, or
/// the loss of the connection before one arrived.
/// </summary>
/// <typeparam name="TResult">The result type.</typeparam>
/// <param name="GoalId">The goal's id.</param>
/// <param name="Status">The <c>action_msgs/GoalStatus</c> code (4 succeeded, 5 canceled, 6 aborted, 0 when refused). A code outside 0 to 6 arrives as 6, with <paramref name="Result"/> <c>false</c> and an <paramref name="Error"/> that names it.</param>
/// <param name="Result">
/// rosbridge's <c>result</c> flag: <c>true</c> when a result arrived, whatever the outcome;
/// <c>false</c> when the goal was refused or failed, and then <paramref name="Error"/> says why.
/// </param>
/// <param name="Values">The result message, when there is one.</param>
/// <param name="Error">Why the goal did not succeed or cancel: the bridge's text, or a line saying none was given; <c>null</c> for status 4 and 5 with <paramref name="Result"/> <c>true</c>.</param>
public sealed record ActionResultReceived<TResult>(string GoalId, int Status, bool Result, TResult? Values, string? Error)
    where TResult : class;

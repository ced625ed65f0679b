namespace RosSharp.Samples.Fibonacci.Ros2;

extern alias ros2;

using System;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

/// <summary>ROS 2's Fibonacci action (<c>action_tutorials_interfaces</c>) for the code the console programs share across dialects.</summary>
public static class Ros2Fibonacci
{
    /// <summary>The messages, and how ROS#'s ROS 2 sample prints and paces them.</summary>
    public static FibonacciMessages<FibonacciGoal, FibonacciFeedback, FibonacciResult> Messages { get; } = new()
    {
        Goal = order => new FibonacciGoal { order = order },
        Order = goal => goal.order,
        Feedback = sequence => new FibonacciFeedback { partial_sequence = sequence },
        FeedbackSequence = feedback => feedback.partial_sequence ?? Array.Empty<int>(),
        Result = sequence => new FibonacciResult { sequence = sequence },
        ResultSequence = result => result.sequence ?? Array.Empty<int>(),
        Separator = ", ",
        ReportsEveryEnd = true,
        ShowsGoalId = true,
        ReferenceStep = TimeSpan.FromMilliseconds(500),
    };

    /// <summary>A ROS 2 client of <paramref name="actionName"/>.</summary>
    public static IActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> CreateClient(RosSocket socket, string actionName) =>
        new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, actionName);

    /// <summary>
    /// A ROS 2 server of <paramref name="actionName"/> running <see cref="FibonacciWork{TGoal, TFeedback, TResult}"/>,
    /// one goal at a time with the others waiting their turn, as ROS#'s ROS 2 server serves them.
    /// </summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action.</param>
    /// <param name="step">The pause between two terms; ROS#'s 500 ms if <c>null</c>.</param>
    /// <param name="log">Where the server's lines go.</param>
    public static IActionServer CreateServer(RosSocket socket, string actionName, TimeSpan? step, Log log)
    {
        var work = new FibonacciWork<FibonacciGoal, FibonacciFeedback, FibonacciResult>(Messages, step ?? Messages.ReferenceStep, log);
        return new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            socket, actionName, work.ExecuteAsync, ActionServerOptions.Default with { Policy = GoalPolicy.Queued, Log = log }, work.Validate);
    }
}

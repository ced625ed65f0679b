namespace RosSharp.Samples.Fibonacci.Ros1;

using System;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;

/// <summary>ROS 1's Fibonacci action (<c>actionlib_tutorials</c>) for the code the console programs share across dialects.</summary>
public static class Ros1Fibonacci
{
    /// <summary>The messages, and how ROS#'s ROS 1 sample prints and paces them.</summary>
    public static FibonacciMessages<FibonacciGoal, FibonacciFeedback, FibonacciResult> Messages { get; } = new()
    {
        Goal = order => new FibonacciGoal { order = order },
        Order = goal => goal.order,
        Feedback = sequence => new FibonacciFeedback { sequence = sequence },
        FeedbackSequence = feedback => feedback.sequence ?? Array.Empty<int>(),
        Result = sequence => new FibonacciResult { sequence = sequence },
        ResultSequence = result => result.sequence ?? Array.Empty<int>(),
        Separator = ",",
        ReferenceStep = TimeSpan.FromSeconds(1),
    };

    /// <summary>An actionlib client of <paramref name="actionName"/>.</summary>
    public static IActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> CreateClient(RosSocket socket, string actionName) =>
        new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, actionName);

    /// <summary>
    /// An actionlib server of <paramref name="actionName"/> running <see cref="FibonacciWork{TGoal, TFeedback, TResult}"/>,
    /// one goal at a time as actionlib's SimpleActionServer (and ROS#'s) serves them: a newer goal preempts the current one.
    /// </summary>
    /// <param name="socket">The connection to rosbridge.</param>
    /// <param name="actionName">The action.</param>
    /// <param name="step">The pause between two terms; ROS#'s 1 s if <c>null</c>.</param>
    /// <param name="log">Where the server's lines go.</param>
    public static IActionServer CreateServer(RosSocket socket, string actionName, TimeSpan? step, Log log)
    {
        var work = new FibonacciWork<FibonacciGoal, FibonacciFeedback, FibonacciResult>(Messages, step ?? Messages.ReferenceStep, log);
        return new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            socket, actionName, work.ExecuteAsync, ActionServerOptions.Default with { Policy = GoalPolicy.Simple, Log = log }, work.Validate);
    }
}

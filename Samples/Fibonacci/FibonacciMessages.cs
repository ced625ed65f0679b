namespace RosSharp.Samples.Fibonacci;

using System;
using RosSharp.RosBridgeClient.Actions;

/// <summary>
/// What really differs between the dialects' Fibonacci actions, for code written once against
/// <see cref="IActionClient{TGoal, TFeedback, TResult}"/> and <see cref="IGoalContext{TGoal, TFeedback, TResult}"/>:
/// ROS 1's <c>actionlib_tutorials</c> and ROS 2's <c>action_tutorials_interfaces</c> name their
/// fields differently, and ROS#'s samples of the two print and pace them differently.
/// </summary>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public sealed class FibonacciMessages<TGoal, TFeedback, TResult>
    where TResult : class
{
    /// <summary>The goal of an order.</summary>
    public required Func<int, TGoal> Goal { get; init; }

    /// <summary>The order a goal asks for.</summary>
    public required Func<TGoal, int> Order { get; init; }

    /// <summary>Feedback carrying the sequence so far.</summary>
    public required Func<int[], TFeedback> Feedback { get; init; }

    /// <summary>The sequence a feedback carries.</summary>
    public required Func<TFeedback, int[]> FeedbackSequence { get; init; }

    /// <summary>A result carrying a sequence.</summary>
    public required Func<int[], TResult> Result { get; init; }

    /// <summary>The sequence a result carries.</summary>
    public required Func<TResult, int[]> ResultSequence { get; init; }

    /// <summary>How ROS#'s sample of the dialect joins the terms it prints (<c>","</c> in ROS 1, <c>", "</c> in ROS 2).</summary>
    public required string Separator { get; init; }

    /// <summary>Whether ROS#'s sample reports every end as a result (ROS 2), or only an end the server sent a result for (ROS 1).</summary>
    public bool ReportsEveryEnd { get; init; }

    /// <summary>Whether ROS#'s sample prints the goal's id with the result (ROS 2's <c>Frame ID</c> line).</summary>
    public bool ShowsGoalId { get; init; }

    /// <summary>The pause between two terms in ROS#'s sample server of the dialect.</summary>
    public required TimeSpan ReferenceStep { get; init; }
}

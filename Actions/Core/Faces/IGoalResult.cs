namespace RosSharp.RosBridgeClient.Actions;

using System;

/// <summary>
/// How a goal ended, whichever dialect it went through: ROS 1's and ROS 2's <c>GoalResult</c>
/// both implement it, and keep their own status type on the concrete record.
/// </summary>
/// <typeparam name="TResult">The result message type.</typeparam>
public interface IGoalResult<TResult>
    where TResult : class
{
    /// <summary>The end in words both dialects share.</summary>
    GoalOutcome Outcome { get; }

    /// <summary>The terminal status as the dialect names it (the ROS 1 or ROS 2 <c>ActionStatus</c>): for display, and for code that knows its dialect.</summary>
    Enum DialectStatus { get; }

    /// <summary>The result message the server sent, also for canceled and most aborted goals; <c>null</c> when none arrived.</summary>
    TResult? Result { get; }

    /// <summary>Whether the goal succeeded (<see cref="Outcome"/> is <see cref="GoalOutcome.Succeeded"/>).</summary>
    bool Succeeded { get; }

    /// <summary>Why the goal did not succeed, when a reason was given; <c>null</c> when it succeeded or none came.</summary>
    string? Error { get; }

    /// <summary>The server's text for the end (ROS 1's status carries one); <c>null</c> where the dialect has none (ROS 2).</summary>
    string? StatusText { get; }
}

namespace RosSharp.RosBridgeClient.Actions;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// One goal on an action server of either dialect, as its execute delegate sees it: ROS 1's and
/// ROS 2's <c>GoalContext</c> implement it, so one delegate written against it serves both. A
/// transition the dialect's state machine does not allow is refused (it returns <c>false</c>)
/// and changes nothing; hand-driven transitions (accepting, rejecting) stay on the concrete class.
/// </summary>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public interface IGoalContext<TGoal, TFeedback, TResult>
    where TResult : class
{
    /// <summary>The action's name.</summary>
    string ActionName { get; }

    /// <summary>The goal's id.</summary>
    string GoalId { get; }

    /// <summary>The goal.</summary>
    TGoal Goal { get; }

    /// <summary>Where the goal stands, in words both dialects share.</summary>
    GoalState State { get; }

    /// <summary>The same, as the dialect names it (the ROS 1 or ROS 2 <c>ActionStatus</c>).</summary>
    Enum DialectStatus { get; }

    /// <summary>Fires when the goal is to be canceled: a client's cancel, the server's stop, a lost connection (ROS 1 also a newer goal that preempts it).</summary>
    CancellationToken CancellationToken { get; }

    /// <summary>Whether a cancel has been asked for.</summary>
    bool IsCancelRequested { get; }

    /// <summary>Publishes feedback, copied as it is now, in order with the goal's transitions; refused unless the goal is active or canceling.</summary>
    bool PublishFeedback(TFeedback feedback);

    /// <summary>Ends the goal as succeeded with <paramref name="result"/>.</summary>
    bool SetSucceeded(TResult result);

    /// <summary>Ends a goal whose cancel was asked for as canceled; <paramref name="result"/> (a partial result, if any) goes to the client.</summary>
    bool SetCanceled(TResult? result);

    /// <summary>
    /// Ends the goal as aborted; <paramref name="result"/> (a partial result, if any) goes to the
    /// client, and so does <paramref name="reason"/> where the dialect carries one (ROS 1's status
    /// text; ROS 2 logs it).
    /// </summary>
    bool SetAborted(TResult? result, string? reason);

    /// <summary>
    /// <see cref="SetSucceeded"/> without holding a thread while the server decides. On a stopped
    /// server it completes at once with <c>false</c>; <paramref name="cancellationToken"/> stops the
    /// wait (with <see cref="OperationCanceledException"/>), not the transition.
    /// </summary>
    Task<bool> SetSucceededAsync(TResult result, CancellationToken cancellationToken = default);

    /// <summary><see cref="SetCanceled"/> without holding a thread while the server decides; as <see cref="SetSucceededAsync"/>.</summary>
    Task<bool> SetCanceledAsync(TResult? result, CancellationToken cancellationToken = default);

    /// <summary><see cref="SetAborted"/> without holding a thread while the server decides; as <see cref="SetSucceededAsync"/>.</summary>
    Task<bool> SetAbortedAsync(TResult? result, string? reason, CancellationToken cancellationToken = default);
}

namespace RosSharp.RosBridgeClient.Actions;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// One goal sent by an <see cref="IActionClient{TGoal, TFeedback, TResult}"/>, whichever dialect
/// carries it: its id, where it stands, its feedback, its result, and a way to cancel it. ROS 1's
/// and ROS 2's <c>GoalHandle</c> implement it; each keeps its own status type on the concrete class.
/// </summary>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public interface IGoalHandle<TFeedback, TResult>
    where TResult : class
{
    /// <summary>The goal's id, known from the moment it was sent.</summary>
    string GoalId { get; }

    /// <summary>The goal's stamp, in UTC, where the dialect has one (ROS 1); <c>null</c> otherwise.</summary>
    DateTime? Stamp { get; }

    /// <summary>Where the goal stands as far as the client can tell; terminal exactly when <see cref="Result"/> has completed.</summary>
    GoalState State { get; }

    /// <summary>The same, as the dialect names it (the ROS 1 or ROS 2 <c>ActionStatus</c>).</summary>
    Enum DialectStatus { get; }

    /// <summary>The server's text for the current status, where the dialect carries one (ROS 1); <c>null</c> otherwise.</summary>
    string? StatusText { get; }

    /// <summary>Completes with the goal's end. It never fails: a missing server or a lost connection is an end too.</summary>
    Task<IGoalResult<TResult>> Result { get; }

    /// <summary>Awaits the goal's end for at most <paramref name="timeout"/>.</summary>
    /// <exception cref="RosTimeoutException">The goal had not ended by then; it goes on.</exception>
    Task<IGoalResult<TResult>> GetResultAsync(TimeSpan timeout, CancellationToken cancellationToken = default);

    /// <summary>The feedback as it arrives, ending when the goal ends; meant for one reader, who loses the oldest if it falls far behind.</summary>
    IAsyncEnumerable<TFeedback> ReadFeedbackAsync(CancellationToken cancellationToken = default);

    /// <summary>Asks the server to cancel the goal; await <see cref="Result"/> for how it then ends (canceled, or as it ended first).</summary>
    /// <returns>A task that completes when the cancel was handed to the connection.</returns>
    Task CancelAsync(CancellationToken cancellationToken = default);
}

namespace RosSharp.RosBridgeClient.Actions;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// An action client of either dialect: ROS 1's (actionlib over topics) and ROS 2's (rosbridge's
/// action operations) async <c>ActionClient</c> implement it, so code written against it serves
/// both. What only one dialect has (ROS 1's cancel by stamp and server timeout, ROS 2's fragment
/// size and compression) stays on the concrete class.
/// </summary>
/// <typeparam name="TGoal">The goal message type.</typeparam>
/// <typeparam name="TFeedback">The feedback message type.</typeparam>
/// <typeparam name="TResult">The result message type.</typeparam>
public interface IActionClient<TGoal, TFeedback, TResult> : IDisposable, IAsyncDisposable
    where TResult : class
{
    /// <summary>The action's name, for example <c>/fibonacci</c>.</summary>
    string ActionName { get; }

    /// <summary>The action type as the dialect names it (ROS 1 <c>pkg/FooAction</c>, ROS 2 <c>pkg/action/Foo</c>).</summary>
    string ActionType { get; }

    /// <summary>Goals sent and not yet ended.</summary>
    int ActiveGoals { get; }

    /// <summary>
    /// Waits for the connection, then up to <paramref name="timeout"/> for a sign of the server:
    /// its status array (ROS 1), or its name in rosapi's list of action servers (ROS 2, which
    /// throws <c>RosapiUnavailableException</c> when rosapi does not answer).
    /// </summary>
    /// <returns>Whether the server was seen in time.</returns>
    /// <exception cref="RosConnectionException">The connection cannot be opened, or closes while waiting.</exception>
    Task<bool> WaitForServerAsync(TimeSpan timeout, CancellationToken cancellationToken = default);

    /// <summary>Waits for the connection, then sends <paramref name="goal"/>; the handle exists before any feedback can arrive.</summary>
    /// <exception cref="RosConnectionException">The connection cannot be opened or is closed.</exception>
    Task<IGoalHandle<TFeedback, TResult>> SendGoalAsync(TGoal goal, CancellationToken cancellationToken = default);
}

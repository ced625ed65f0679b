namespace RosSharp.RosBridgeClient.Actions;

using System;
using System.Threading.Tasks;

/// <summary>
/// An action server of either dialect, once made: ROS 1's and ROS 2's async <c>ActionServer</c>
/// implement it. Each goal reaches the server's execute delegate as an
/// <see cref="IGoalContext{TGoal, TFeedback, TResult}"/>, so one delegate serves both dialects;
/// how goals are queued and what the server publishes besides results and feedback (ROS 1's
/// status array) are the dialect's, set through its options.
/// </summary>
public interface IActionServer : IAsyncDisposable
{
    /// <summary>The action's name.</summary>
    string ActionName { get; }

    /// <summary>The action type as the dialect names it.</summary>
    string ActionType { get; }

    /// <summary>Goals received and not yet ended.</summary>
    int ActiveGoals { get; }

    /// <summary>Advertises the action; goals arrive from then on. Once; later calls do nothing.</summary>
    /// <exception cref="RosConnectionException">The socket is closed.</exception>
    /// <exception cref="ObjectDisposedException">The server was stopped; a new one must take over.</exception>
    void Start();

    /// <summary>Stops taking goals, ends every goal still under way, and withdraws the action.</summary>
    Task StopAsync();
}

namespace RosSharp.Samples.Fibonacci;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>What the console programs need of a Fibonacci client, whichever ROS generation it speaks.</summary>
public interface IFibonacciActionClient
{
    /// <summary>
    /// Waits up to <paramref name="timeout"/> for the action server: its status array (ROS 1), or
    /// its name in rosapi's <c>/rosapi/action_servers</c> (ROS 2; throws
    /// <c>RosapiUnavailableException</c> (ROS 2) when rosapi
    /// is not answering).
    /// </summary>
    /// <returns>Whether a server answered in time.</returns>
    Task<bool> WaitForServerAsync(TimeSpan timeout, CancellationToken cancellationToken = default);

    /// <summary>Sends a goal of <paramref name="order"/>; its outcome is <see cref="Outcome"/>.</summary>
    void SendGoal(int order);

    /// <summary>Asks the server to cancel the goal.</summary>
    void CancelGoal();

    /// <summary>Completes when the goal sent last has ended.</summary>
    Task<FibonacciOutcome> Outcome { get; }
}

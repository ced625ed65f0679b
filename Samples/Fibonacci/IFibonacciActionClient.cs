namespace RosSharp.Samples.Fibonacci;

using System.Threading.Tasks;

/// <summary>What the console programs need of a Fibonacci client, whichever ROS generation it speaks.</summary>
public interface IFibonacciActionClient
{
    /// <summary>Sends a goal of <paramref name="order"/>; its outcome is <see cref="Outcome"/>.</summary>
    void SendGoal(int order);

    /// <summary>Asks the server to cancel the goal.</summary>
    void CancelGoal();

    /// <summary>Completes when the goal sent last has ended.</summary>
    Task<FibonacciOutcome> Outcome { get; }
}

namespace RosSharp.Samples.Fibonacci;

using System;

/// <summary>What the console programs need of a Fibonacci server, whichever ROS generation it speaks.</summary>
public interface IFibonacciActionServer
{
    /// <summary>The pause between two terms.</summary>
    TimeSpan StepDelay { get; set; }

    /// <summary>Starts serving goals.</summary>
    void Initialize();

    /// <summary>Stops serving; goals under way end.</summary>
    void Terminate();
}

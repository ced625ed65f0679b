namespace RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;

using RosSharp.RosBridgeClient;

/// <summary>ROS 1 Fibonacci goal.</summary>
public class FibonacciGoal : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "actionlib_tutorials/FibonacciGoal";

    /// <summary>How many terms past the first two to compute.</summary>
    public int order { get; set; }
}

namespace RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

using RosSharp.RosBridgeClient;

/// <summary>ROS 2 Fibonacci goal.</summary>
public class FibonacciGoal : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_tutorials_interfaces/action/FibonacciGoal";

    /// <summary>How many terms past the first two to compute.</summary>
    public int order { get; set; }
}

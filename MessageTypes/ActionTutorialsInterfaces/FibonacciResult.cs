namespace RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

using RosSharp.RosBridgeClient;

/// <summary>ROS 2 Fibonacci result.</summary>
public class FibonacciResult : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_tutorials_interfaces/action/FibonacciResult";

    /// <summary>The sequence.</summary>
    public int[] sequence { get; set; } = System.Array.Empty<int>();
}

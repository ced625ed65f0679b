namespace RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;

using RosSharp.RosBridgeClient;

/// <summary>ROS 1 Fibonacci result.</summary>
public class FibonacciResult : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "actionlib_tutorials/FibonacciResult";

    /// <summary>The sequence.</summary>
    public int[] sequence { get; set; } = System.Array.Empty<int>();
}

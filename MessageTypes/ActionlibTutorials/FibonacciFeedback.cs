namespace RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;

using RosSharp.RosBridgeClient;

/// <summary>ROS 1 Fibonacci feedback.</summary>
public class FibonacciFeedback : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "actionlib_tutorials/FibonacciFeedback";

    /// <summary>The sequence so far.</summary>
    public int[] sequence { get; set; } = System.Array.Empty<int>();
}

namespace RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

using RosSharp.RosBridgeClient;

/// <summary>ROS 2 Fibonacci feedback.</summary>
public class FibonacciFeedback : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_tutorials_interfaces/action/FibonacciFeedback";

    /// <summary>The sequence so far.</summary>
    public int[] partial_sequence { get; set; } = System.Array.Empty<int>();
}

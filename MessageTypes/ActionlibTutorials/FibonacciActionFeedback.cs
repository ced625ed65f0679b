namespace RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;

using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;

/// <summary>ROS 1 Fibonacci feedback with its header and status.</summary>
public class FibonacciActionFeedback : ActionFeedback<FibonacciFeedback>
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "actionlib_tutorials/FibonacciActionFeedback";
}

namespace RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;

using RosSharp.RosBridgeClient;

/// <summary>The ROS 1 Fibonacci action's messages together.</summary>
public class FibonacciAction : Actionlib.Action<FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "actionlib_tutorials/FibonacciAction";
}

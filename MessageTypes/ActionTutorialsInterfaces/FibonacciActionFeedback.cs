namespace RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.MessageTypes.Action;

/// <summary>ROS 2 Fibonacci feedback as rosbridge carries it.</summary>
public class FibonacciActionFeedback : ActionFeedback<FibonacciFeedback>
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_tutorials_interfaces/action/FibonacciActionFeedback";
}

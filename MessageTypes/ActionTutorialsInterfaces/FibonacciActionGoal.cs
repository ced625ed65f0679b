namespace RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.MessageTypes.Action;

/// <summary>ROS 2 Fibonacci goal as rosbridge carries it.</summary>
public class FibonacciActionGoal : ActionGoal<FibonacciGoal>
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "action_tutorials_interfaces/action/FibonacciActionGoal";
}

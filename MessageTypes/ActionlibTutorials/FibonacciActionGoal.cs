namespace RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;

using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;

/// <summary>ROS 1 Fibonacci goal with its header and goal id.</summary>
public class FibonacciActionGoal : ActionGoal<FibonacciGoal>
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "actionlib_tutorials/FibonacciActionGoal";
}

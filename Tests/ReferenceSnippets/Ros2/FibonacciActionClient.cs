extern alias ros2;

// Verbatim from the reference (ROS2 Humble, FibonacciActionClient); only usings and the namespace added.
// The flattened text of the reference lost the line break after each // comment; it is restored, nothing else.
using System;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using ros2::RosSharp.RosBridgeClient.Actionlib;

namespace RosSharp.RosBridgeClient.ReferenceSnippets.Ros2
{
public class FibonacciActionClient : ActionClient<FibonacciAction, FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
{
public FibonacciActionClient(string actionName, RosSocket rosSocket)
{
this.actionName = actionName;
this.rosSocket = rosSocket;
action = new FibonacciAction();
goalStatus = new GoalStatus();
}

public override void SetActionGoal(FibonacciGoal fibonacciOrder, bool feedback = true, int fragmentSize = int.MaxValue, string compression = "none") { action.action_goal.action = actionName; action.action_goal.args = fibonacciOrder; action.action_goal.feedback = feedback; action.action_goal.fragment_size = fragmentSize; action.action_goal.compression = compression; }

public override FibonacciActionGoal GetActionGoal() { return action.action_goal; }

protected override void OnStatusUpdated() { // Not implemented for this particular application
}

protected override void OnFeedbackReceived() { Console.WriteLine("Feedback received: " + GetFeedbackString()); }

protected override void OnResultReceived() { Console.WriteLine("Result received: " + GetResultString()); Console.WriteLine("Status: " + GetStatusString()); Console.WriteLine("Result (success?): " + lastResultSuccess); Console.WriteLine("Frame ID: " + action.action_result.id); }

public string GetStatusString() { if (goalStatus != null) { return ((ActionStatus)(goalStatus.status)).ToString(); } return ""; }

public string GetFeedbackString() { if (action != null) return String.Join(", ", action.action_feedback.values.partial_sequence); return ""; }

public string GetResultString() { if (action != null) return String.Join(", ", action.action_result.values.sequence); return ""; }
}
}

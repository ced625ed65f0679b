// Verbatim from the reference (ROS1 Noetic, FibonacciActionClient); only usings and the namespace added.
// The flattened text of the reference lost the line break after each // comment; it is restored, nothing else.
using System;
using System.Collections.Generic;
using System.Threading;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.RosBridgeClient.Actionlib;

namespace RosSharp.RosBridgeClient.ReferenceSnippets.Ros1
{
public class FibonacciActionClient : ActionClient<FibonacciAction, FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
{
public int fibonacciOrder;
public string status = "";
public string feedback = "";
public string result = "";
public FibonacciActionClient(string actionName, RosSocket rosSocket)
{
this.actionName = actionName;
this.rosSocket = rosSocket;
action = new FibonacciAction();
goalStatus = new MessageTypes.Actionlib.GoalStatus();
}

protected override FibonacciActionGoal GetActionGoal() { action.action_goal.goal.order = fibonacciOrder; return action.action_goal; }

protected override void OnStatusUpdated() { // Not implemented for this particular application
}

protected override void OnFeedbackReceived() { // Not implemented for this particular application since get string directly returns stored feedback
}

protected override void OnResultReceived() { // Not implemented for this particular application since get string directly returns stored result
}

public string GetStatusString() { if (goalStatus != null) { return ((ActionStatus)(goalStatus.status)).ToString(); } return ""; }

public string GetFeedbackString() { if (action != null) return String.Join(",", action.action_feedback.feedback.sequence); return ""; }

public string GetResultString() { if (action != null) return String.Join(",", action.action_result.result.sequence); return ""; }
}
}

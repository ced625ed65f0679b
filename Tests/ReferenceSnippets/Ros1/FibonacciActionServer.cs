// Verbatim from the reference (ROS1 Noetic, FibonacciActionServer); only usings and the namespace added.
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
public class FibonacciActionServer : ActionServer<FibonacciAction, FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
{
private ManualResetEvent isProcessingGoal = new ManualResetEvent(false);
private Thread goalHandler;
public FibonacciActionServer(string actionName, RosSocket rosSocket, Log log)
{
this.actionName = actionName;
this.rosSocket = rosSocket;
this.log = log;
action = new FibonacciAction();
}

protected override void OnGoalReceived() { if (IsGoalValid()) { SetAccepted("Fibonacci Action Server: The goal has been accepted"); } else { SetRejected("Fibonacci Action Server: Cannot generate fibonacci sequence of order less than 1"); } }

protected override void OnGoalRecalling(GoalID goalID) { // Left blank for this example
}

protected override void OnGoalRejected() { log("Cannot generate fibonacci sequence of order less than 1. Goal Rejected"); }

protected override void OnGoalActive() { goalHandler = new Thread(ExecuteFibonacciGoal); goalHandler.Start(); }

protected override void OnGoalPreempting() { isProcessingGoal.Reset(); goalHandler.Join(); }

protected override void OnGoalSucceeded() { isProcessingGoal.Reset(); Thread.Sleep((int)timeStep * 1000); UpdateAndPublishStatus(ActionStatus.SUCCEEDED); }

protected override void OnGoalAborted() { // Left blank for this example
}

protected override void OnGoalCanceled() { PublishResult(); }

protected bool IsGoalValid() { return action.action_goal.goal.order >= 1; }

private void ExecuteFibonacciGoal() { isProcessingGoal.Set(); List<int> sequence = new List<int> { 0, 1 }; action.action_feedback.feedback.sequence = sequence.ToArray(); PublishFeedback(); for (int i = 1; i < action.action_goal.goal.order; i++) { if (!isProcessingGoal.WaitOne(0)) { action.action_result.result.sequence = sequence.ToArray(); SetCanceled(); return; } sequence.Add(sequence[i] + sequence[i - 1]); action.action_feedback.feedback.sequence = sequence.ToArray(); PublishFeedback(); Thread.Sleep(1000); } action.action_result.result.sequence = sequence.ToArray(); SetSucceeded(); }

public string GetFeedbackSequenceString() { if (action != null) return String.Join(",", action.action_feedback.feedback.sequence); return ""; }
}
}

extern alias ros2;

// Verbatim from the reference (ROS2 Humble, FibonacciActionServer); only usings and the namespace added.
// The flattened text of the reference lost the line break after each // comment; it is restored, nothing else.
using System;
using System.Collections.Generic;
using System.Threading;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using ros2::RosSharp.RosBridgeClient.Actionlib;

namespace RosSharp.RosBridgeClient.ReferenceSnippets.Ros2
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

protected override void OnGoalReceived() { if (IsGoalValid()) { SetExecuting(); // The goal is valid, proceed to execution
} else { SetAborted(); // Reject the goal if it's invalid
log("Fibonacci Action Server: Cannot generate fibonacci sequence of order less than 1."); } }

protected override void OnGoalExecuting() { log("Fibonacci Action Server: Accepted, executing."); goalHandler = new Thread(ExecuteFibonacciGoal); goalHandler.Start(); }

protected override void OnGoalCanceling() { log("Fibonacci Action Server: Cancelling."); isProcessingGoal.Reset(); // Reset goal processing flag
goalHandler.Join(); // Wait for the goal processing to complete
}

protected override void OnGoalSucceeded() { log("Fibonacci Action Server: Succeeded."); isProcessingGoal.Reset(); UpdateAndPublishStatus(ActionStatus.STATUS_SUCCEEDED); }

protected override void OnGoalAborted() { log("Fibonacci Action Server: Aborted."); isProcessingGoal.Reset(); // Reset goal processing
goalHandler.Join(); // Ensure goal handler is completed
action.action_result.result = false; // Set the result to false (aborted)
PublishResult(); // Publish the result
}

protected override void OnGoalCanceled() { log("Fibonacci Action Server: Canceled."); action.action_result.result = true; // Set result to true (canceled)
PublishResult(); // Publish the result
}

protected bool IsGoalValid() { return action.action_goal.args.order >= 1; }

private void ExecuteFibonacciGoal() { isProcessingGoal.Set(); Thread.Sleep(500); // Simulate some delay
List<int> sequence = new List<int> { 0, 1 }; action.action_feedback.values.partial_sequence = sequence.ToArray(); PublishFeedback(); // Publish feedback to the client
for (int i = 1; i < action.action_goal.args.order; i++) { if (!isProcessingGoal.WaitOne(0)) { action.action_result.values.sequence = sequence.ToArray(); if (this.GetStatus() != ActionStatus.STATUS_ABORTED) { SetCanceled(); // If goal was preempted, cancel the goal
} return; } sequence.Add(sequence[i] + sequence[i - 1]); action.action_feedback.values.partial_sequence = sequence.ToArray(); PublishFeedback(); // Publish feedback to the client
log("Fibonacci Action Server: Publishing feedback: " + GetFeedbackSequenceString()); Thread.Sleep(500); // Simulate delay between calculations
} action.action_result.values.sequence = sequence.ToArray(); // Final sequence
action.action_result.result = true; // Goal succeeded
SetSucceeded(); log("Final result: " + GetResultSequenceString()); }

public string GetFeedbackSequenceString() { if (action != null) return String.Join(", ", action.action_feedback.values.partial_sequence); return ""; }

public string GetResultSequenceString() { if (action != null) return String.Join(", ", action.action_result.values.sequence); return ""; }
}
}

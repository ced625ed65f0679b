// The reference's ROS 1 console examples, verbatim inside the smallest class that holds them.
// The "..." of the reference (what a program does between its steps) is a parameter here.
using System;
using System.Threading;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;

namespace RosSharp.RosBridgeClient.ReferenceSnippets.Ros1
{
public static class FibonacciClientConsole
{
private static RosSocket rosSocket;
private static FibonacciActionClient fibonacciActionClient;

public static void Main(string uri, string actionName)
{
rosSocket = new RosSocket(new RosBridgeClient.Protocols.WebSocketNetProtocol(uri)); fibonacciActionClient = new FibonacciActionClient(actionName, rosSocket);
fibonacciActionClient.fibonacciOrder = 5; fibonacciActionClient.SendGoal();
do { Console.WriteLine(fibonacciActionClient.GetFeedbackString()); Console.WriteLine(fibonacciActionClient.GetStatusString()); Thread.Sleep(100); } while (fibonacciActionClient.goalStatus.status != GoalStatus.SUCCEEDED); Thread.Sleep(500); Console.WriteLine(fibonacciActionClient.GetResultString()); Console.WriteLine(fibonacciActionClient.GetStatusString());
fibonacciActionClient.CancelGoal();
rosSocket.Close();
}
}

public static class FibonacciServerConsole
{
static readonly string uri = "ws://localhost:9090";
static readonly string actionName = "/fibonacci";
private static RosSocket rosSocket;
private static FibonacciActionServer fibonacciActionServer;
private static ManualResetEvent isWaitingForGoal = new ManualResetEvent(false);

public static void Main(string[] args)
{
rosSocket = new RosSocket(new RosBridgeClient.Protocols.WebSocketNetProtocol(uri));
// Initialize server
fibonacciActionServer = new FibonacciActionServer(actionName, rosSocket, new Log(x => Console.WriteLine(x)));
fibonacciActionServer.Initialize();
isWaitingForGoal.Set();
Console.WriteLine("Waiting for goal");
Thread waitForGoal = new Thread(WaitForGoal);
waitForGoal.Start();
Between?.Invoke();
isWaitingForGoal.Reset();
waitForGoal.Join();
fibonacciActionServer.Terminate();
rosSocket.Close();
}

private static void WaitForGoal()
{
while (isWaitingForGoal.WaitOne(0))
{
fibonacciActionServer.PublishStatus();
Thread.Sleep(50);
}
}

/// The reference's "...": what the program does while the server runs.
public static Action Between;
}
}

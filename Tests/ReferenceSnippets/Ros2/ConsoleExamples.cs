extern alias ros2;

// The reference's ROS 2 console examples, verbatim inside the smallest class that holds them.
// The "..." of the reference (what a program does between start and end) is a parameter here.
using System;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

namespace RosSharp.RosBridgeClient.ReferenceSnippets.Ros2
{
public static class FibonacciClientConsole
{
private static RosSocket rosSocket;
private static FibonacciActionClient fibonacciActionClient;

public static void Main(string[] args)
{
rosSocket = new RosSocket(new RosBridgeClient.Protocols.WebSocketNetProtocol("ws://localhost:9090")); fibonacciActionClient = new FibonacciActionClient("/fibonacci", rosSocket); fibonacciActionClient.Initialize();
fibonacciActionClient.SetActionGoal(new FibonacciGoal { order = 5 }); fibonacciActionClient.SendGoal();
if (!fibonacciActionClient.lastResultSuccess) { Console.WriteLine("Action not completed. Cancelling..."); fibonacciActionClient.CancelGoal(); Console.ReadKey(true); } else { Console.WriteLine("Action completed."); }
rosSocket.Close();
}
}

public static class FibonacciServerConsole
{
static readonly string uri = "ws://localhost:9090";
static readonly string actionName = "/fibonacci";
private static RosSocket rosSocket;
private static FibonacciActionServer fibonacciActionServer;

public static void Main(string[] args)
{
rosSocket = new RosSocket(new RosBridgeClient.Protocols.WebSocketNetProtocol(uri));
fibonacciActionServer = new FibonacciActionServer(actionName, rosSocket, new Log(x => Console.WriteLine(x)));
fibonacciActionServer.Initialize();
Between?.Invoke();
fibonacciActionServer.Terminate();
rosSocket.Close();
}

/// The reference's "...": what the program does while the server runs.
public static Action Between;
}
}

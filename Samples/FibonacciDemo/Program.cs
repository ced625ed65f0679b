// The whole round trip in one command: an embedded rosbridge, a Fibonacci server and a
// Fibonacci client, each on its own WebSocket. Exits 0 when the goal succeeds.
using System;
using System.CommandLine;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Samples.Fibonacci;
using RosSharp.Samples.Fibonacci.CommandLine;
using RosSharp.Samples.Fibonacci.Ros1;
using RosSharp.Samples.Fibonacci.Ros2;

var ros = new Option<int>("--ros") { Description = "ROS generation: 1 (actionlib over topics) or 2 (rosbridge action operations)", DefaultValueFactory = _ => 2 };
ros.AcceptOnlyFromAmong("1", "2");
var order = new Option<int>("--order") { Description = $"the Fibonacci order, 1 to {FibonacciSequence.MaxOrder}", DefaultValueFactory = _ => 10 };
var step = new Option<TimeSpan?>("--step") { Description = "pause between two terms [default: 200ms]", CustomParser = DurationParser.Parse };

var root = new RootCommand("Runs a Fibonacci action server and client through an embedded rosbridge, and prints the round trip.");
root.Options.Add(ros);
root.Options.Add(order);
root.Options.Add(step);
root.SetAction(async (parsed, stop) =>
{
    int dialect = parsed.GetValue(ros);
    int goalOrder = parsed.GetValue(order);
    TimeSpan delay = parsed.GetValue(step) ?? TimeSpan.FromMilliseconds(200);
    const string actionName = "/fibonacci";

    await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 }, stop);
    Console.WriteLine($"Embedded rosbridge on {bridge.Uri}; ROS {dialect}, action {actionName}, order {goalOrder}.");

    await using var serverSocket = new RosSocket(new WebSocketNetProtocol(bridge.Uri), RosSocketOptions.Default with { AutoConnect = false });
    await using var clientSocket = new RosSocket(new WebSocketNetProtocol(bridge.Uri), RosSocketOptions.Default with { AutoConnect = false });
    await serverSocket.ConnectAsync(stop);
    await clientSocket.ConnectAsync(stop);

    var serverLog = new Log(line => Console.WriteLine("[server] " + line));
    await using IActionServer server = dialect == 1
        ? Ros1Fibonacci.CreateServer(serverSocket, actionName, delay, serverLog)
        : Ros2Fibonacci.CreateServer(serverSocket, actionName, delay, serverLog);
    server.Start();
    // The client's goal must not overtake the server's advertisement on its way through the bridge.
    await serverSocket.PingAsync(cancellationToken: stop);

    return dialect == 1
        ? await RoundTripAsync(Ros1Fibonacci.CreateClient(clientSocket, actionName), Ros1Fibonacci.Messages)
        : await RoundTripAsync(Ros2Fibonacci.CreateClient(clientSocket, actionName), Ros2Fibonacci.Messages);

    // The client's half, the same code for either dialect.
    async Task<int> RoundTripAsync<TGoal, TFeedback, TResult>(IActionClient<TGoal, TFeedback, TResult> client, FibonacciMessages<TGoal, TFeedback, TResult> messages)
        where TResult : class
    {
        using IActionClient<TGoal, TFeedback, TResult> owned = client;
        (_, Task<FibonacciOutcome> outcome) = await FibonacciGoals.SendAsync(client, messages, goalOrder, line => Console.WriteLine("[client] " + line), stop);

        TimeSpan limit = TimeSpan.FromSeconds(10) + TimeSpan.FromTicks(delay.Ticks * Math.Max(goalOrder, 1));
        if (await Task.WhenAny(outcome, Task.Delay(limit, stop)) != outcome)
        {
            Console.Error.WriteLine($"error: the goal did not end within {limit.TotalSeconds:0.#} s.");
            return ProgramRunner.UsageOrConnectionError;
        }

        FibonacciOutcome result = await outcome;
        await server.StopAsync();
        Console.WriteLine(result.Succeeded ? "Demo finished: the goal succeeded." : $"Demo finished: the goal ended {result.Status}" + (result.Error is null ? "." : $": {result.Error}"));
        return result.Succeeded ? 0 : 1;
    }
});

return await ProgramRunner.RunAsync(root, args);

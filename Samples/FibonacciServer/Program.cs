// The Fibonacci action server: serves goals through a rosbridge until Ctrl+C or SIGTERM.
using System;
using System.CommandLine;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.Samples.Fibonacci;
using RosSharp.Samples.Fibonacci.CommandLine;
using RosSharp.Samples.Fibonacci.Ros1;
using RosSharp.Samples.Fibonacci.Ros2;

var connection = new ConnectionOptions();
var step = new Option<TimeSpan?>("--step")
{
    Description = "pause between two terms, for example 500ms or 0 [default: 1s for ROS 1, 500ms for ROS 2, as the reference]",
    CustomParser = DurationParser.Parse,
};

var reconnect = new Option<bool>("--reconnect")
{
    Description = "when the connection to rosbridge breaks (a bridge restart), reconnect with backoff and go on serving instead of exiting",
};

var root = new RootCommand("Serves the Fibonacci action through rosbridge, logging as the reference server does.");
connection.AddTo(root);
root.Options.Add(step);
root.Options.Add(reconnect);
root.SetAction(async (parsed, stop) =>
{
    using ILoggerFactory logging = ConsoleLogging.Create(parsed.GetValue(connection.Verbose));
    await using RosSocket socket = connection.CreateSocket(parsed, logging, parsed.GetValue(reconnect) ? ReconnectOptions.On : null);
    try
    {
        await socket.ConnectAsync(stop);
    }
    catch (RosConnectionException e)
    {
        Console.Error.WriteLine("error: " + e.Message);
        return ProgramRunner.UsageOrConnectionError;
    }

    int ros = parsed.GetValue(connection.Ros);
    string actionName = parsed.GetValue(connection.Action)!;
    var log = new Log(line => Console.WriteLine(line));
    await using IActionServer server = ros == 1
        ? Ros1Fibonacci.CreateServer(socket, actionName, parsed.GetValue(step), log)
        : Ros2Fibonacci.CreateServer(socket, actionName, parsed.GetValue(step), log);
    server.Start();
    Console.WriteLine($"Fibonacci action server (ROS {ros}) on {actionName} at {socket.Uri}. Waiting for goals; Ctrl+C stops.");
    var stopped = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
    using (stop.Register(() => stopped.TrySetResult(true)))
    {
        await Task.WhenAny(stopped.Task, socket.Completion);
    }

    await server.StopAsync();
    if (!stop.IsCancellationRequested)
    {
        Console.Error.WriteLine("error: the connection to rosbridge was lost" + (socket.CloseReason is null ? "." : $": {socket.CloseReason.Message}"));
        return 1;
    }

    await socket.CloseAsync();
    Console.WriteLine("Fibonacci action server stopped.");
    return 0;
});

return await ProgramRunner.RunAsync(root, args);

extern alias ros2;

// The Fibonacci action client: sends one goal to a rosbridge, prints the feedback and the result.
// Exit codes: 0 the goal ended as asked (succeeded; canceled with --cancel-after), 1 it ended
// otherwise, 2 usage error, unreachable bridge, no action server, or timeout.
using System;
using System.CommandLine;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using RosSharp.Samples.Fibonacci;
using RosSharp.Samples.Fibonacci.CommandLine;
using RosSharp.Samples.Fibonacci.Ros1;
using RosSharp.Samples.Fibonacci.Ros2;

var connection = new ConnectionOptions();
var order = new Option<int>("--order")
{
    Description = $"the Fibonacci order to ask for: 1 and above; 0 and below are refused by the server, and above {FibonacciSequence.MaxOrder} a goal is aborted when its next term would overflow int32",
    Required = true,
};
var cancelAfter = new Option<TimeSpan?>("--cancel-after")
{
    Description = "cancel the goal after this long, for example 1.5s; the goal should then end canceled",
    CustomParser = DurationParser.Parse,
};
var timeout = new Option<TimeSpan?>("--timeout")
{
    Description = "give up when the goal has not ended this long after it was sent [default: 30s]",
    CustomParser = DurationParser.Parse,
};

var serverTimeout = new Option<TimeSpan?>("--server-timeout")
{
    Description = "wait this long for the action server before sending the goal, 0 not to wait [default: 5s]; "
        + "ROS 1 waits for its status, ROS 2 asks rosapi (/rosapi/action_servers), and without rosapi it cannot check and sends anyway",
    CustomParser = DurationParser.Parse,
};

var root = new RootCommand("Sends a Fibonacci goal through rosbridge and prints its feedback and result.");
connection.AddTo(root);
root.Options.Add(order);
root.Options.Add(cancelAfter);
root.Options.Add(timeout);
root.Options.Add(serverTimeout);
root.SetAction(async (parsed, stop) =>
{
    bool verbose = parsed.GetValue(connection.Verbose);
    using ILoggerFactory logging = ConsoleLogging.Create(verbose);
    await using RosSocket socket = connection.CreateSocket(parsed, logging);
    try
    {
        await socket.ConnectAsync(stop);
    }
    catch (RosConnectionException e)
    {
        Console.Error.WriteLine("error: " + e.Message);
        return ProgramRunner.UsageOrConnectionError;
    }

    string actionName = parsed.GetValue(connection.Action)!;
    int goalOrder = parsed.GetValue(order);

    // A progress bar at a terminal, the reference's lines when redirected.
    var progress = FeedbackProgress.ForConsole(goalOrder, verbose);
    bool statusShown = false;
    Action<string> output = line =>
    {
        statusShown |= line.StartsWith("Status: ", StringComparison.Ordinal);
        progress.WriteLine(line);
    };
    return parsed.GetValue(connection.Ros) == 1
        ? await RunAsync(Ros1Fibonacci.CreateClient(socket, actionName), Ros1Fibonacci.Messages)
        : await RunAsync(Ros2Fibonacci.CreateClient(socket, actionName), Ros2Fibonacci.Messages);

    // One goal through either dialect's client: the same code, whichever dialect the client speaks.
    async Task<int> RunAsync<TGoal, TFeedback, TResult>(IActionClient<TGoal, TFeedback, TResult> client, FibonacciMessages<TGoal, TFeedback, TResult> messages)
        where TResult : class
    {
        using IActionClient<TGoal, TFeedback, TResult> owned = client;

        // The real ROS 2 bridge never answers a goal to an action nobody serves: ask first.
        TimeSpan serverWait = parsed.GetValue(serverTimeout) ?? TimeSpan.FromSeconds(5);
        bool serverKnown = false;
        if (serverWait > TimeSpan.Zero)
        {
            try
            {
                if (!await client.WaitForServerAsync(serverWait, stop))
                {
                    Console.Error.WriteLine($"no action server {actionName} answered within {serverWait.TotalSeconds:0.###} s");
                    return ProgramRunner.UsageOrConnectionError;
                }

                serverKnown = true;
            }
            catch (RosapiUnavailableException e)
            {
                Console.Error.WriteLine($"warning: {e.Message}; sending the goal anyway");
            }
            catch (OperationCanceledException) when (stop.IsCancellationRequested)
            {
                Console.Error.WriteLine("Interrupted before the goal was sent.");
                return 1;
            }
        }

        (IGoalHandle<TFeedback, TResult> goal, Task<FibonacciOutcome> outcome) = await FibonacciGoals.SendAsync(client, messages, goalOrder, output, CancellationToken.None);

        TimeSpan? cancelDelay = parsed.GetValue(cancelAfter);
        if (cancelDelay is { } delay)
        {
            _ = Task.Delay(delay, stop).ContinueWith(
                _ =>
                {
                    progress.WriteLine("Canceling the goal.");
                    Observe(goal.CancelAsync());
                },
                CancellationToken.None,
                TaskContinuationOptions.OnlyOnRanToCompletion,
                TaskScheduler.Default);
        }

        TimeSpan limit = parsed.GetValue(timeout) ?? TimeSpan.FromSeconds(30);
        Task finished = await Task.WhenAny(outcome, Task.Delay(limit, stop));
        progress.Complete();
        if (finished != outcome)
        {
            if (stop.IsCancellationRequested)
            {
                try
                {
                    await goal.CancelAsync();
                }
                catch (RosConnectionException)
                {
                    // The connection is gone: there is no server left to tell.
                }

                Console.Error.WriteLine("Interrupted; asked the server to cancel the goal.");
                return 1;
            }

            Console.Error.WriteLine(serverKnown
                ? $"error: the goal did not end within {limit.TotalSeconds:0.###} s; the action server {actionName} may be gone."
                : $"error: the goal did not end within {limit.TotalSeconds:0.###} s; the action server {actionName} may be gone, or there may be none.");
            return ProgramRunner.UsageOrConnectionError;
        }

        FibonacciOutcome result = await outcome;
        if (!statusShown)
        {
            // A goal that ended here without a result from the server (canceled before it left,
            // lost) prints no result lines; its status is still worth a line.
            Console.WriteLine("Status: " + result.Status);
        }

        bool asAsked = cancelDelay is null ? result.Succeeded : result.Canceled;
        if (!asAsked)
        {
            Console.Error.WriteLine($"The goal ended {result.Status}" + (result.Error is null ? "." : $": {result.Error}"));
        }

        await socket.CloseAsync();
        return asAsked ? 0 : 1;
    }
});

return await ProgramRunner.RunAsync(root, args);

// A cancel nobody awaits: its failure (a closed socket) is the socket's news, already told.
static void Observe(Task task) =>
    _ = task.ContinueWith(static t => _ = t.Exception, CancellationToken.None, TaskContinuationOptions.OnlyOnFaulted | TaskContinuationOptions.ExecuteSynchronously, TaskScheduler.Default);

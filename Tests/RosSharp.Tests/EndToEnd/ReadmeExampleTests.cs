namespace RosSharp.Tests.EndToEnd;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.RosBridgeClient.Protocols;
using Xunit;
using ros2::RosSharp.RosBridgeClient.Actionlib;

// The documentation's code, as written there (README.md and docs/porting-from-ros-sharp.md), so it cannot drift from the library; DocumentedExampleTests checks that the pages still show it.
[TestKind(Kind.Integration)]
public class ReadmeExampleTests
{
    [Fact]
    public async Task The_async_face_example_of_the_readme_runs_as_written()
    {
        await using var session = await BridgeSession.StartAsync();
        Uri uri = session.Bridge.Uri;
        using var timeout = new CancellationTokenSource(TimeSpan.FromSeconds(30));
        CancellationToken ct = timeout.Token;
        var printed = new List<string>();

#pragma warning disable IDE0011 // The README writes its feedback loop on one line, without braces.
        // --- from README.md, "In code", ROS 2 (Console.WriteLine captured) ---
        await using var socket = new RosSocket(new WebSocketNetProtocol(uri), RosSocketOptions.Default with { AutoConnect = false });
        await socket.ConnectAsync(ct);

        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, "/fibonacci",
            async goal =>
            {
                var sequence = new List<int> { 0, 1 };
                for (int i = 1; i < goal.Goal.order && !goal.CancellationToken.IsCancellationRequested; i++)
                {
                    sequence.Add(sequence[^1] + sequence[^2]);
                    goal.PublishFeedback(new FibonacciFeedback { partial_sequence = sequence.ToArray() });
                    await Task.Delay(10, ct);
                }

                return new FibonacciResult { sequence = sequence.ToArray() };
            });
        await server.StartAsync(ct);

        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, "/fibonacci");
        var handle = await client.SendGoalAsync(new FibonacciGoal { order = 10 }, ct);
        await foreach (var feedback in handle.ReadFeedbackAsync(ct)) printed.Add(string.Join(", ", feedback.partial_sequence));
        var result = await handle.GetResultAsync(TimeSpan.FromSeconds(30), ct);
        // --- end of the documented code ---
#pragma warning restore IDE0011

        Assert.Equal(ActionStatus.STATUS_SUCCEEDED, result.Status);
        Assert.Equal(new[] { 0, 1, 1, 2, 3, 5, 8, 13, 21, 34, 55 }, result.Result!.sequence);
        Assert.Equal("0, 1, 1, 2, 3, 5, 8, 13, 21, 34, 55", printed.Last());
    }

    [Fact]
    public async Task The_reference_face_example_of_the_readme_runs_as_written()
    {
        await using var session = await BridgeSession.StartAsync();
        RosSocket serverSocket = await session.ConnectAsync();
        var server = new RosSharp.Samples.Fibonacci.Ros2.FibonacciActionServer("/fibonacci", serverSocket, _ => { }) { StepDelay = TimeSpan.Zero };
        server.Initialize();
        await serverSocket.PingAsync();

        // --- from docs/porting-from-ros-sharp.md, "The ROS# face" ---
        var rosSocket = new RosSocket(new WebSocketNetProtocol(session.Bridge.Uri));
        var fibonacciActionClient = new RosSharp.Samples.Fibonacci.Ros2.FibonacciActionClient("/fibonacci", rosSocket);
        fibonacciActionClient.Initialize();
        fibonacciActionClient.SetActionGoal(new FibonacciGoal { order = 5 });
        fibonacciActionClient.SendGoal();
        await fibonacciActionClient.Outcome.WaitAsync(TimeSpan.FromSeconds(30));
        bool success = fibonacciActionClient.lastResultSuccess;
        rosSocket.Close();
        // --- end of the documented code ---

        Assert.True(success);
        Assert.Equal("0, 1, 1, 2, 3, 5", fibonacciActionClient.GetResultString());
    }
}

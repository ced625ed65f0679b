namespace RosSharp.Tests.EndToEnd;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Support.Ros1;
using Xunit;
using RosSharp.RosBridgeClient.Actionlib;
using FibonacciActionClient = RosSharp.Samples.Fibonacci.Ros1.FibonacciActionClient;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros1.FibonacciActionServer;

// ROS 1 goals over actionlib's topics through the embedded bridge, over real WebSockets: our
// reference-face Fibonacci server and clients of both faces.
[TestKind(Kind.Integration)]
public class Ros1ActionTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task Cancel_before_the_first_feedback_ends_the_goal_canceled()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        StartServer(await session.ConnectAsync(), name, TimeSpan.FromMilliseconds(200));
        await using var client = await ConnectedClientAsync(session, name);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = client.SendGoal(new FibonacciGoal { order = 20 });
        await goal.CancelAsync();
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Contains(result.Status, new[] { ActionStatus.PREEMPTED, ActionStatus.RECALLED });
    }

    [Fact]
    public async Task Order_0_is_refused_and_ends_rejected_with_the_reason()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        StartServer(await session.ConnectAsync(), name, TimeSpan.Zero);
        await using var client = await ConnectedClientAsync(session, name);

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal { order = 0 }).GetResultAsync(Limit);

        Assert.Equal(ActionStatus.REJECTED, result.Status);
        Assert.Contains(FibonacciSequence.OrderTooSmall, result.StatusText, StringComparison.Ordinal);
    }

    [Fact]
    public async Task An_order_above_46_runs_until_its_next_term_would_overflow_and_ends_aborted_with_the_terms_so_far()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        StartServer(await session.ConnectAsync(), name, TimeSpan.Zero);
        await using var client = await ConnectedClientAsync(session, name);

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal { order = 50 }).GetResultAsync(Limit);

        Assert.Equal(ActionStatus.ABORTED, result.Status);
        Assert.Contains(FibonacciSequence.OrderTooLarge, result.StatusText, StringComparison.Ordinal);
        Assert.Equal(FibonacciSequence.Of(FibonacciSequence.MaxOrder), result.Result!.sequence);
    }

    [Fact]
    public async Task A_goal_for_an_action_nobody_serves_ends_lost_within_about_a_second()
    {
        await using var session = await BridgeSession.StartAsync();
        await using var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), BridgeSession.UniqueName("nobody"));

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal { order = 3 }).GetResultAsync(TimeSpan.FromSeconds(3));

        Assert.Equal(ActionStatus.LOST, result.Status);
        Assert.Contains("no action server", result.StatusText, StringComparison.Ordinal);
    }

    [Fact]
    public async Task Two_clients_goals_on_one_server_are_told_apart_by_id()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        RosSocket serverSocket = await session.ConnectAsync();
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            serverSocket,
            name,
            goal => Task.FromResult(new FibonacciResult { sequence = FibonacciSequence.Of(goal.Goal.order) }));
        server.Start();
        await using var first = await ConnectedClientAsync(session, name);
        await using var second = await ConnectedClientAsync(session, name);

        GoalHandle<FibonacciFeedback, FibonacciResult>[] goals = Enumerable.Range(1, 20)
            .Select(i => (i % 2 == 0 ? first : second).SendGoal(new FibonacciGoal { order = i }))
            .ToArray();
        GoalResult<FibonacciResult>[] results = await Task.WhenAll(goals.Select(g => g.GetResultAsync(Limit)));

        Assert.Equal(20, goals.Select(g => g.GoalId).Distinct().Count());
        for (int i = 0; i < goals.Length; i++)
        {
            Assert.Equal(ActionStatus.SUCCEEDED, results[i].Status);
            Assert.Equal(i + 2, results[i].Result!.sequence.Length);
        }
    }

    [Fact]
    public async Task The_reference_face_client_polls_to_success_as_the_reference_console_does()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        StartServer(await session.ConnectAsync(), name, TimeSpan.Zero);
        var lines = new ConcurrentQueue<string>();
        var client = new FibonacciActionClient(name, await session.ConnectAsync(), lines.Enqueue);

        client.fibonacciOrder = 5;
        client.SendGoal();
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.True(outcome.Succeeded);
        Assert.Equal(GoalStatus.SUCCEEDED, client.goalStatus.status);
        Assert.Equal("0,1,1,2,3,5", client.GetResultString());
        Assert.True(client.lastResultSuccess);
        Assert.Equal(client.GoalId, client.goalStatus.goal_id.id);
        Assert.Contains("Result received: 0,1,1,2,3,5", lines);
    }

    private static FibonacciActionServer StartServer(RosSocket socket, string name, TimeSpan step)
    {
        var server = new FibonacciActionServer(name, socket, _ => { }) { StepDelay = step };
        server.Initialize();
        return server;
    }

    private static async Task<ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>> ConnectedClientAsync(BridgeSession session, string name)
    {
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);
        Assert.True(await client.WaitForServerAsync(Limit), "the action server never published its status");
        return client;
    }
}

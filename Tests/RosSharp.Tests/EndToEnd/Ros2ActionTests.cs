namespace RosSharp.Tests.EndToEnd;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.Samples.Fibonacci;
using RosSharp.Samples.Fibonacci.Ros2;
using Xunit;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using FibonacciActionClient = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionClient;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionServer;

// ROS 2 goals through the embedded bridge over real WebSockets: our reference-face Fibonacci
// server and clients of both faces.
[TestKind(Kind.Integration)]
public class Ros2ActionTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task Cancel_before_the_first_feedback_ends_canceled()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await StartServerAsync(await session.ConnectAsync(), name, TimeSpan.FromMilliseconds(200));
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = client.SendGoal(new FibonacciGoal { order = 20 });
        await goal.CancelAsync();
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_CANCELED, result.Status);
        Assert.True(result.Result!.sequence.Length < 21);
    }

    [Theory]
    [InlineData("reference")]
    [InlineData("async")]
    public async Task Order_0_is_refused_and_the_client_sees_it_aborted_within_a_second_with_the_reason_in_the_servers_log(string face)
    {
        // The server answers result:false and no values, which rosbridge turns into an abort: a
        // string reason in values (as before) is dropped by rosbridge and its client waits for ever.
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        var serverLog = new ConcurrentQueue<string>();
        await StartServerAsync(face, await session.ConnectAsync(log: serverLog.Enqueue), name, TimeSpan.Zero, serverLog);
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 0 });
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(TimeSpan.FromSeconds(1));

        Assert.Equal(ActionStatus.STATUS_ABORTED, result.Status);
        Assert.False(result.Succeeded);
        Assert.Contains("status 6", result.Error, StringComparison.Ordinal);
        Assert.Contains(serverLog, line => line.Contains(FibonacciSequence.OrderTooSmall, StringComparison.Ordinal));
    }

    [Theory]
    [InlineData("reference")]
    [InlineData("async")]
    public async Task An_order_above_46_runs_until_its_next_term_would_overflow_and_ends_aborted_with_the_terms_so_far(string face)
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        var serverLog = new ConcurrentQueue<string>();
        await StartServerAsync(face, await session.ConnectAsync(log: serverLog.Enqueue), name, TimeSpan.Zero, serverLog);
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 50 });
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_ABORTED, result.Status);
        Assert.Equal(FibonacciSequence.Of(FibonacciSequence.MaxOrder), result.Result!.sequence);
        Assert.Contains(serverLog, line => line.Contains(FibonacciSequence.OrderTooLarge, StringComparison.Ordinal));
    }

    [Fact]
    public async Task A_handler_that_throws_ends_its_goal_aborted_at_the_client_within_a_second()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("throwing");
        var serverLog = new ConcurrentQueue<string>();
        RosSocket serverSocket = await session.ConnectAsync(log: serverLog.Enqueue);
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            serverSocket, name, _ => throw new InvalidOperationException("the handler broke"));
        await server.StartAsync();
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 3 });
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(TimeSpan.FromSeconds(1));

        Assert.Equal(ActionStatus.STATUS_ABORTED, result.Status);
        Assert.Contains("status 6", result.Error, StringComparison.Ordinal);
        Assert.Contains(serverLog, line => line.Contains("the handler broke", StringComparison.Ordinal));
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task An_order_above_46_canceled_before_it_overflows_ends_canceled_as_in_the_reference_order_50_flow()
    {
        // The embedded bridge relays this cancel while the goal runs. The real ROS 2 bridge (2.1)
        // runs send_action_goal on the connection's only inbound thread unless started with
        // send_action_goals_in_new_thread:=true, and then reads the cancel only after the goal ended.
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await StartServerAsync(await session.ConnectAsync(), name, TimeSpan.FromMilliseconds(50));
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);
        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 50 }, _ => firstFeedback.TrySetResult(true));
        await firstFeedback.Task.WaitAsync(Limit);

        await goal.CancelAsync();
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_CANCELED, result.Status);
        Assert.True(result.Result!.sequence.Length < FibonacciSequence.MaxOrder + 1);
    }

    [Fact]
    public async Task A_goal_for_an_action_nobody_serves_fails_within_a_second()
    {
        // The embedded bridge answers at once; the real ROS 2 bridge never answers such a goal,
        // so against it only the client's own timeout ends it.
        await using var session = await BridgeSession.StartAsync();
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), BridgeSession.UniqueName("nobody"));

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 3 });
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(TimeSpan.FromSeconds(1));

        Assert.Equal(ActionStatus.STATUS_ABORTED, result.Status);
        Assert.False(string.IsNullOrWhiteSpace(result.Error));
    }

    [Fact]
    public async Task When_the_client_disconnects_mid_goal_the_server_goal_is_canceled()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        var ended = new TaskCompletionSource<ActionStatus>(TaskCreationOptions.RunContinuationsAsynchronously);
        var started = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            await session.ConnectAsync(),
            name,
            async goal =>
            {
                _ = goal.Completion.ContinueWith(t => ended.TrySetResult(t.Result), TaskScheduler.Default);
                started.TrySetResult(true);
                await Task.Delay(Timeout.Infinite, goal.CancellationToken);
                return new FibonacciResult();
            });
        await server.StartAsync();
        RosSocket clientSocket = await session.ConnectAsync();
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(clientSocket, name);
        await client.SendGoalAsync(new FibonacciGoal { order = 5 });
        await started.Task.WaitAsync(Limit);

        await clientSocket.CloseAsync();

        Assert.Equal(ActionStatus.STATUS_CANCELED, await ended.Task.WaitAsync(Limit));
    }

    [Fact]
    public async Task A_hundred_concurrent_goals_on_one_server_each_get_their_own_correct_result()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        var executor = new FibonacciExecutor(TimeSpan.FromMilliseconds(5));
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name, executor.ExecuteAsync, validate: FibonacciExecutor.Validate);
        await server.StartAsync();
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        int[] orders = Enumerable.Range(0, 100).Select(i => 1 + (i % FibonacciSequence.MaxOrder)).ToArray();
        GoalHandle<FibonacciFeedback, FibonacciResult>[] goals = await Task.WhenAll(orders.Select(o => client.SendGoalAsync(new FibonacciGoal { order = o })));
        GoalResult<FibonacciResult>[] results = await Task.WhenAll(goals.Select(g => g.GetResultAsync(TimeSpan.FromSeconds(30))));

        Assert.Equal(100, goals.Select(g => g.GoalId).Distinct().Count());
        for (int i = 0; i < orders.Length; i++)
        {
            Assert.Equal(ActionStatus.STATUS_SUCCEEDED, results[i].Status);
            Assert.Equal(FibonacciPrefix(orders[i] + 1), results[i].Result!.sequence);
        }
    }

    [Fact]
    public async Task The_reference_face_client_reports_status_result_and_success()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await StartServerAsync(await session.ConnectAsync(), name, TimeSpan.Zero);
        var lines = new ConcurrentQueue<string>();
        var client = new FibonacciActionClient(name, await session.ConnectAsync(), lines.Enqueue);
        client.Initialize();

        client.SetActionGoal(new FibonacciGoal { order = 3 });
        client.SendGoal();
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.True(outcome.Succeeded);
        Assert.True(client.lastResultSuccess);
        Assert.Equal("STATUS_SUCCEEDED", client.GetStatusString());
        Assert.Equal("0, 1, 1, 2", client.GetResultString());
        Assert.Contains("Frame ID: " + client.GoalId, lines);
        Assert.Contains("Feedback received: 0, 1, 1", lines);
        Assert.Contains("Result received: 0, 1, 1, 2", lines);
        Assert.Contains("Status: STATUS_SUCCEEDED", lines);
    }

    [Fact]
    public async Task The_reference_face_client_surfaces_a_refusal_instead_of_dropping_it()
    {
        await using var session = await BridgeSession.StartAsync();
        var client = new FibonacciActionClient(BridgeSession.UniqueName("nobody"), await session.ConnectAsync(), _ => { });

        client.SendGoal(5);
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.False(client.lastResultSuccess);
        Assert.Equal("STATUS_ABORTED", client.GetStatusString());
        Assert.False(string.IsNullOrWhiteSpace(client.lastResultError));
        Assert.Equal(outcome.Error, client.lastResultError);
    }

    private static int[] FibonacciPrefix(int length)
    {
        var terms = new List<int> { 0, 1 };
        while (terms.Count < length)
        {
            terms.Add(terms[^1] + terms[^2]);
        }

        return terms.Take(length).ToArray();
    }

    /// <summary>Our Fibonacci server of either face: ROS#'s reference one, or the async face with <see cref="FibonacciExecutor"/>.</summary>
    private static async Task StartServerAsync(string face, RosSocket socket, string name, TimeSpan step, ConcurrentQueue<string> log)
    {
        if (face == "reference")
        {
            var server = new FibonacciActionServer(name, socket, log.Enqueue) { StepDelay = step };
            server.Initialize();
            await socket.PingAsync();
            return;
        }

        var engine = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            socket, name, new FibonacciExecutor(step).ExecuteAsync, validate: FibonacciExecutor.Validate);
        await engine.StartAsync();
    }

    /// <summary>Our reference-face Fibonacci server on <paramref name="socket"/>, advertised by the time it returns.</summary>
    internal static async Task<FibonacciActionServer> StartServerAsync(RosSocket socket, string name, TimeSpan step)
    {
        var server = new FibonacciActionServer(name, socket, _ => { }) { StepDelay = step };
        server.Initialize();
        // A client's goal must not overtake the advertisement on its way through the bridge.
        await socket.PingAsync();
        return server;
    }
}

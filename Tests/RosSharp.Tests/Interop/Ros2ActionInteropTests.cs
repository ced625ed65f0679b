namespace RosSharp.Tests.Interop;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros2;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Bridge;
using RosSharp.Tests.EndToEnd;
using Xunit;
using FibonacciActionClient = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionClient;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionServer;

// ROS 2 actions between roslibjs's Action and our library, through the embedded bridge: a
// roslibjs client against our reference-face Fibonacci server, and both our client faces against
// a roslibjs Action.advertise server.
public class Ros2ActionInteropTests
{
    private static readonly TimeSpan Limit = NodePeer.Limit;

    [Fact]
    public async Task A_roslibjs_goal_to_our_server_succeeds_with_feedback_and_the_whole_sequence()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        ConcurrentQueue<string> serverLog = await StartFibonacciServerAsync(session, name, TimeSpan.FromMilliseconds(5));

        await using NodePeer client = await NodePeer.StartAsync("ros2-action-client.mjs", session.Bridge.Uri, "--action", name, "--order", "5");
        List<JsonElement> events = await client.ReadThroughAsync("action_result");
        await client.ExitsCleanlyAsync();

        // The bridge answered under roslibjs's own goal id, send_action_goal:<action>:<uuid>.
        Assert.StartsWith($"send_action_goal:{name}:", events.OfKind("goal_sent").Single().Str("id"));
        Assert.Equal(new[] { 2, 3, 4, 5, 6 }, events.OfKind("feedback").Select(e => e.Ints("values", "partial_sequence").Length));
        Assert.Equal(new[] { 0, 1, 1, 2, 3, 5 }, events.OfKind("result").Single().Ints("values", "sequence"));
        Assert.Empty(events.OfKind("failed"));
        Assert.Equal((int)ActionStatus.STATUS_SUCCEEDED, events[^1].At("status").GetInt32());
        Assert.True(events[^1].At("result").GetBoolean());
        await Wait.UntilAsync(() => serverLog.Contains("Fibonacci Action Server: Succeeded."), "our server logs the success");
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task A_roslibjs_cancel_in_the_middle_ends_canceled_with_the_partial_sequence()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        ConcurrentQueue<string> serverLog = await StartFibonacciServerAsync(session, name, TimeSpan.FromMilliseconds(50));

        await using NodePeer client = await NodePeer.StartAsync("ros2-action-client.mjs", session.Bridge.Uri, "--action", name, "--order", "40", "--cancel-after-feedback", "2");
        List<JsonElement> events = await client.ReadThroughAsync("action_result");
        await client.ExitsCleanlyAsync();

        Assert.Single(events.OfKind("cancel_sent"));
        // roslibjs hands a canceled goal to its failed callback, naming the status.
        Assert.Contains("Action was canceled", events.OfKind("failed").Single().Str("message"));
        Assert.Empty(events.OfKind("result"));
        JsonElement end = events[^1];
        Assert.Equal((int)ActionStatus.STATUS_CANCELED, end.At("status").GetInt32());
        Assert.True(end.At("result").GetBoolean());
        int[] partial = end.Ints("values", "sequence");
        Assert.InRange(partial.Length, 3, 40);
        Assert.Equal(FibonacciSequence.Of(partial.Length - 1), partial);
        await Wait.UntilAsync(() => serverLog.Contains("Fibonacci Action Server: Canceled."), "our server logs the cancel");
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task Order_0_from_roslibjs_is_refused_and_roslibjs_reports_the_failure_with_the_reason()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        ConcurrentQueue<string> serverLog = await StartFibonacciServerAsync(session, name, TimeSpan.Zero);

        await using NodePeer client = await NodePeer.StartAsync("ros2-action-client.mjs", session.Bridge.Uri, "--action", name, "--order", "0");
        List<JsonElement> events = await client.ReadThroughAsync("action_result");
        await client.ExitsCleanlyAsync();

        string? failure = events.OfKind("failed").Single().Str("message");
        Assert.Contains("Action was aborted", failure);
        Assert.Contains(FibonacciSequence.OrderTooSmall, failure);
        Assert.Empty(events.OfKind("feedback"));
        Assert.Equal((int)ActionStatus.STATUS_ABORTED, events[^1].At("status").GetInt32());
        Assert.False(events[^1].At("result").GetBoolean());
        Assert.Contains("Fibonacci Action Server: " + FibonacciSequence.OrderTooSmall, serverLog);
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task Our_client_goal_to_a_roslibjs_server_succeeds_with_its_feedback_and_result()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await StartRoslibjsServerAsync(session, name, "succeed");
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        var feedback = new ConcurrentQueue<int[]>();
        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 6 }, f => feedback.Enqueue(f.partial_sequence));
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_SUCCEEDED, result.Status);
        Assert.Null(result.Error);
        Assert.Equal(FibonacciSequence.Of(6), result.Result!.sequence);
        Assert.Equal(new[] { 2, 3, 4, 5, 6, 7 }, feedback.Select(f => f.Length));
        JsonElement received = await server.NextAsync("goal");
        Assert.Equal(6, received.At("args", "order").GetInt32());
        // The advertiser sees the bridge's id, not ours.
        Assert.StartsWith($"action_goal:{name}:", received.Str("id"));
        await server.NextAsync("succeeded");
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task Our_client_cancel_reaches_a_roslibjs_server_whose_setCanceled_ends_the_goal_canceled()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await StartRoslibjsServerAsync(session, name, "cancel");
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 10 }, _ => firstFeedback.TrySetResult(true));
        await firstFeedback.Task.WaitAsync(Limit);
        await goal.CancelAsync();
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_CANCELED, result.Status);
        Assert.Equal(new[] { 0, 1 }, result.Result!.sequence);
        Assert.Equal(ActionStatus.STATUS_CANCELED, goal.Status);
        string? bridgeId = (await server.NextAsync("goal")).Str("id");
        Assert.Equal(bridgeId, (await server.NextAsync("cancel_received")).Str("id"));
        await server.NextAsync("canceled");
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }

    [Theory]
    [InlineData("succeed", ActionStatus.STATUS_SUCCEEDED)]
    [InlineData("cancel", ActionStatus.STATUS_CANCELED)]
    public async Task A_roslibjs_server_ending_a_goal_without_a_result_reaches_our_client_with_the_status_and_no_error(string mode, ActionStatus status)
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await NodePeer.StartAsync("ros2-action-server.mjs", session.Bridge.Uri, "--action", name, "--mode", mode, "--bare", "1");
        await server.WhenReadyAsync();
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 3 }, _ => firstFeedback.TrySetResult(true));
        if (mode == "cancel")
        {
            await firstFeedback.Task.WaitAsync(Limit);
            await goal.CancelAsync();
        }

        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(status, result.Status);
        Assert.Null(result.Result);
        Assert.Null(result.Error);
        await server.NextAsync(mode == "cancel" ? "canceled" : "succeeded");
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task A_roslibjs_setFailed_reaches_our_client_as_aborted_with_an_error()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await StartRoslibjsServerAsync(session, name, "fail");
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 4 });
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_ABORTED, result.Status);
        Assert.False(result.Succeeded);
        Assert.Contains("status 6", result.Error);
        await server.NextAsync("failed");
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task The_reference_face_client_succeeds_against_a_roslibjs_server()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await StartRoslibjsServerAsync(session, name, "succeed");
        var lines = new ConcurrentQueue<string>();
        var client = new FibonacciActionClient(name, await session.ConnectAsync(), lines.Enqueue);
        client.Initialize();

        client.SendGoal(5);
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.True(outcome.Succeeded);
        Assert.True(client.lastResultSuccess);
        Assert.Null(client.lastResultError);
        Assert.Equal("STATUS_SUCCEEDED", client.GetStatusString());
        Assert.Equal("0, 1, 1, 2, 3, 5", client.GetResultString());
        Assert.Contains("Feedback received: 0, 1, 1, 2", lines);
        Assert.Contains("Status: STATUS_SUCCEEDED", lines);
        await server.NextAsync("succeeded");
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task The_reference_face_client_reports_STATUS_CANCELED_after_a_roslibjs_setCanceled()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await StartRoslibjsServerAsync(session, name, "cancel");
        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        var client = new FibonacciActionClient(name, await session.ConnectAsync(), line =>
        {
            if (line.StartsWith("Feedback received", StringComparison.Ordinal))
            {
                firstFeedback.TrySetResult(true);
            }
        });
        client.Initialize();

        client.SendGoal(10);
        await firstFeedback.Task.WaitAsync(Limit);
        client.CancelGoal();
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.True(outcome.Canceled);
        Assert.Equal("STATUS_CANCELED", client.GetStatusString());
        Assert.False(client.lastResultSuccess);
        Assert.Equal("0, 1", client.GetResultString());
        await server.NextAsync("canceled");
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task The_reference_face_client_reports_STATUS_ABORTED_and_no_success_after_a_roslibjs_setFailed()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await StartRoslibjsServerAsync(session, name, "fail");
        var client = new FibonacciActionClient(name, await session.ConnectAsync(), _ => { });
        client.Initialize();

        client.SendGoal(4);
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.False(outcome.Succeeded);
        Assert.False(client.lastResultSuccess);
        Assert.Equal("STATUS_ABORTED", client.GetStatusString());
        Assert.Contains("status 6", client.lastResultError);
        await server.NextAsync("failed");
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }

    private static async Task<ConcurrentQueue<string>> StartFibonacciServerAsync(BridgeSession session, string name, TimeSpan step)
    {
        RosSocket socket = await session.ConnectAsync();
        var log = new ConcurrentQueue<string>();
        var server = new FibonacciActionServer(name, socket, log.Enqueue) { StepDelay = step };
        server.Initialize();
        // roslibjs's goal comes on another connection: it must not overtake the advertisement.
        await socket.PingAsync();
        return log;
    }

    private static async Task<NodePeer> StartRoslibjsServerAsync(BridgeSession session, string name, string mode)
    {
        NodePeer server = await NodePeer.StartAsync("ros2-action-server.mjs", session.Bridge.Uri, "--action", name, "--mode", mode);
        // Its advertisement has made its round trip: our goal cannot overtake it.
        await server.WhenReadyAsync();
        return server;
    }
}

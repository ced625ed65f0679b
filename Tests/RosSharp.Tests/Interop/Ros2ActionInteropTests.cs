namespace RosSharp.Tests.Interop;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Bridge;
using Xunit;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using FibonacciActionClient = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionClient;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionServer;

// ROS 2 actions between roslibjs's Action and our library, through the embedded bridge: a
// roslibjs client against our reference-face Fibonacci server, and both our client faces against
// a roslibjs Action.advertise server.
[Collection(InteropCollection.Name)]
[TestKind(Kind.Interop)]
public class Ros2ActionInteropTests
{
    private static readonly TimeSpan Limit = NodePeer.Limit;

    [Fact]
    public async Task A_roslibjs_goal_to_our_server_succeeds_with_feedback_and_the_whole_sequence()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        ConcurrentQueue<string> serverLog = await StartFibonacciServerAsync(run, TimeSpan.FromMilliseconds(5));

        List<JsonElement> events = await RunRoslibjsClientAsync(run, "--order", "5");

        // The bridge answered under roslibjs's own goal id, send_action_goal:<action>:<uuid>.
        Assert.StartsWith($"send_action_goal:{run.Name}:", events.OfKind("goal_sent").Single().Str("id"));
        Assert.Equal(new[] { 2, 3, 4, 5, 6 }, events.OfKind("feedback").Select(e => e.Ints("values", "partial_sequence").Length));
        Assert.Equal(new[] { 0, 1, 1, 2, 3, 5 }, events.OfKind("result").Single().Ints("values", "sequence"));
        Assert.Empty(events.OfKind("failed"));
        Assert.Equal((int)ActionStatus.STATUS_SUCCEEDED, events[^1].At("status").GetInt32());
        Assert.True(events[^1].At("result").GetBoolean());
        await Wait.UntilAsync(() => serverLog.Contains("Fibonacci Action Server: Succeeded."), "our server logs the success");
        run.AssertBridgeLoggedNoErrors();
    }

    [Theory]
    [InlineData("goal")]
    [InlineData("all")]
    public async Task A_roslibjs_cancel_in_the_middle_ends_canceled_with_the_partial_sequence(string cancel)
    {
        // cancelGoal(id) sends cancel_action_goal; cancelAllGoals() calls <action>/_action/cancel_goal.
        await using var run = await InteropSession.StartAsync("fibonacci");
        ConcurrentQueue<string> serverLog = await StartFibonacciServerAsync(run, TimeSpan.FromMilliseconds(50));

        List<JsonElement> events = await RunRoslibjsClientAsync(run, "--order", "40", "--cancel-after-feedback", "2", "--cancel", cancel);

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
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task Order_0_from_roslibjs_is_refused_and_roslibjs_reports_the_goal_aborted()
    {
        // Our server aborts (result:false, no values); the bridge hands roslibjs what rosbridge
        // would: status 6 with result:true and an empty result. The reason is in our server's log.
        await using var run = await InteropSession.StartAsync("fibonacci");
        ConcurrentQueue<string> serverLog = await StartFibonacciServerAsync(run, TimeSpan.Zero);

        List<JsonElement> events = await RunRoslibjsClientAsync(run, "--order", "0");

        string? failure = events.OfKind("failed").Single().Str("message");
        Assert.Contains("Action was aborted", failure);
        Assert.Empty(events.OfKind("feedback"));
        Assert.Equal((int)ActionStatus.STATUS_ABORTED, events[^1].At("status").GetInt32());
        Assert.True(events[^1].At("result").GetBoolean());
        Assert.Equal("{}", events[^1].At("values").GetRawText());
        Assert.Contains("Fibonacci Action Server: " + FibonacciSequence.OrderTooSmall, serverLog);
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task Our_client_cancel_reaches_a_roslibjs_server_whose_setCanceled_ends_the_goal_canceled()
    {
        // The embedded bridge relays this cancel while the goal runs. The real ROS 2 bridge (2.1)
        // runs send_action_goal on the connection's only inbound thread unless started with
        // send_action_goals_in_new_thread:=true, and then reads the cancel only after the goal ended.
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "cancel");
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await run.ConnectAsync(), run.Name);

        GoalResult<FibonacciResult> result = await CancelAfterFirstFeedbackAsync(client, 10);

        Assert.Equal(ActionStatus.STATUS_CANCELED, result.Status);
        Assert.Equal(new[] { 0, 1 }, result.Result!.sequence);
        string? bridgeId = (await server.NextAsync("goal")).Str("id");
        Assert.Equal(bridgeId, (await server.NextAsync("cancel_received")).Str("id"));
        await server.EndsWithAsync("canceled");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task A_roslibjs_setFailed_reaches_our_client_as_aborted_with_an_error()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "fail");
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await run.ConnectAsync(), run.Name);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 4 });
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_ABORTED, result.Status);
        Assert.False(result.Succeeded);
        Assert.Contains("status 6", result.Error);
        await server.EndsWithAsync("failed");
        run.AssertBridgeLoggedNoErrors();
    }

    // roslibjs's setSucceeded/setCanceled without a result send result:true and no values, which
    // the real ROS 2 bridge drops (action_result.py reads message["values"]): the goal never ends.
    // The embedded bridge refuses the answer to roslibjs and ends the goal aborted for our client.
    [Theory]
    [InlineData("succeed")]
    [InlineData("cancel")]
    public async Task A_roslibjs_server_ending_a_goal_without_a_result_reaches_our_client_as_aborted(string mode)
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, mode, "--bare", "1");
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await run.ConnectAsync(), run.Name);

        GoalResult<FibonacciResult> result = mode == "cancel"
            ? await CancelAfterFirstFeedbackAsync(client, 3)
            : await (await client.SendGoalAsync(new FibonacciGoal { order = 3 })).GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_ABORTED, result.Status);
        Assert.Contains("status 6", result.Error, StringComparison.Ordinal);
        await server.EndsWithAsync(mode == "cancel" ? "canceled" : "succeeded");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task The_reference_face_client_succeeds_against_a_roslibjs_server()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "succeed");
        var lines = new ConcurrentQueue<string>();
        var client = new FibonacciActionClient(run.Name, await run.ConnectAsync(), lines.Enqueue);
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
        await server.EndsWithAsync("succeeded");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task The_reference_face_client_reports_STATUS_CANCELED_after_a_roslibjs_setCanceled()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "cancel");
        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        var client = new FibonacciActionClient(run.Name, await run.ConnectAsync(), line =>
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
        await server.EndsWithAsync("canceled");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task The_reference_face_client_reports_STATUS_ABORTED_and_no_success_after_a_roslibjs_setFailed()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "fail");
        var client = new FibonacciActionClient(run.Name, await run.ConnectAsync(), _ => { });
        client.Initialize();

        client.SendGoal(4);
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.False(outcome.Succeeded);
        Assert.False(client.lastResultSuccess);
        Assert.Equal("STATUS_ABORTED", client.GetStatusString());
        Assert.Contains("status 6", client.lastResultError);
        await server.EndsWithAsync("failed");
        run.AssertBridgeLoggedNoErrors();
    }

    private static Task<ConcurrentQueue<string>> StartFibonacciServerAsync(InteropSession run, TimeSpan step) =>
        run.StartFibonacciServerAsync((socket, log) => new FibonacciActionServer(run.Name, socket, log) { StepDelay = step }.Initialize());

    /// <summary>Runs the roslibjs client to its end and returns its events, the last one the action_result as it arrived.</summary>
    private static Task<List<JsonElement>> RunRoslibjsClientAsync(InteropSession run, params string[] arguments) =>
        run.RunPeerAsync("ros2-action-client.mjs", "action_result", new[] { "--action", run.Name }.Concat(arguments).ToArray());

    private static Task<NodePeer> StartRoslibjsServerAsync(InteropSession run, string mode, params string[] arguments) =>
        run.StartReadyPeerAsync("ros2-action-server.mjs", new[] { "--action", run.Name, "--mode", mode }.Concat(arguments).ToArray());

    private static async Task<GoalResult<FibonacciResult>> CancelAfterFirstFeedbackAsync(ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client, int order)
    {
        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = order }, _ => firstFeedback.TrySetResult(true));
        await firstFeedback.Task.WaitAsync(Limit);
        await goal.CancelAsync();
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);
        Assert.Equal(result.Status, goal.Status);
        return result;
    }
}

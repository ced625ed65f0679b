namespace RosSharp.Tests.Interop;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Bridge;
using Xunit;
using RosSharp.RosBridgeClient.Actionlib;
using FibonacciActionClient = RosSharp.Samples.Fibonacci.Ros1.FibonacciActionClient;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros1.FibonacciActionServer;

// ROS 1 actionlib goals between roslibjs and our action engine, through the embedded bridge: a
// roslibjs ActionClient and Goal against our reference-face Fibonacci server, and both our
// client faces against a roslibjs SimpleActionServer.
[Collection(InteropCollection.Name)]
[TestKind(Kind.Interop)]
public class Ros1ActionInteropTests
{
    private static readonly TimeSpan Limit = NodePeer.Limit;

    [Fact]
    public async Task A_roslibjs_goal_to_our_server_succeeds_with_feedback_and_statuses_under_its_own_id()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        ConcurrentQueue<string> serverLog = await StartFibonacciServerAsync(run, TimeSpan.FromMilliseconds(5));

        List<JsonElement> events = await RunRoslibjsClientAsync(run, "--order", "5");

        Assert.Equal(new[] { 2, 3, 4, 5, 6 }, events.OfKind("feedback").Select(e => e.Ints("values", "sequence").Length));
        JsonElement end = events[^1];
        Assert.Equal(FibonacciSequence.Of(5), end.Ints("values", "sequence"));
        Assert.Equal(GoalStatus.SUCCEEDED, end.At("status").GetInt32());
        AssertStatusesFollowActionlib(events, GoalStatus.ACTIVE, GoalStatus.SUCCEEDED);
        await Wait.UntilAsync(() => serverLog.Contains("Fibonacci Action Server: Succeeded."), "our server logs the success");
        run.AssertBridgeLoggedNoErrors();
    }

    [Theory]
    [InlineData("goal")]
    [InlineData("all")]
    public async Task A_roslibjs_cancel_after_feedback_preempts_the_goal_with_the_partial_sequence(string cancel)
    {
        // Goal.cancel publishes {id}; ActionClient.cancel publishes {}: both without a stamp.
        await using var run = await InteropSession.StartAsync("fibonacci");
        ConcurrentQueue<string> serverLog = await StartFibonacciServerAsync(run, TimeSpan.FromMilliseconds(50));

        List<JsonElement> events = await RunRoslibjsClientAsync(run, "--order", "40", "--cancel-after-feedback", "2", "--cancel", cancel);

        Assert.Single(events.OfKind("cancel_sent"));
        JsonElement end = events[^1];
        Assert.Equal(GoalStatus.PREEMPTED, end.At("status").GetInt32());
        int[] partial = end.Ints("values", "sequence");
        Assert.InRange(partial.Length, 3, 40);
        Assert.Equal(FibonacciSequence.Of(partial.Length - 1), partial);
        AssertStatusesFollowActionlib(events, GoalStatus.ACTIVE, GoalStatus.PREEMPTING, GoalStatus.PREEMPTED);
        await Wait.UntilAsync(() => serverLog.Contains("Fibonacci Action Server: Canceled."), "our server logs the cancel");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task Order_0_from_roslibjs_is_rejected_with_the_reason()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        await StartFibonacciServerAsync(run, TimeSpan.Zero);

        List<JsonElement> events = await RunRoslibjsClientAsync(run, "--order", "0");

        Assert.Empty(events.OfKind("feedback"));
        Assert.Equal(GoalStatus.REJECTED, events[^1].At("status").GetInt32());
        Assert.Empty(events[^1].Ints("values", "sequence"));
        AssertStatusesFollowActionlib(events, GoalStatus.REJECTED);
        Assert.Contains(FibonacciSequence.OrderTooSmall, events.OfKind("status").Last().Str("text"));
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task Our_client_cancel_preempts_the_goal_at_a_roslibjs_server()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "preempt");
        await using ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client = await ConnectedClientAsync(run);
        var firstFeedback = new TaskCompletionSource<int[]>(TaskCreationOptions.RunContinuationsAsynchronously);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = client.SendGoal(new FibonacciGoal { order = 10 }, f => firstFeedback.TrySetResult(f.sequence));
        Assert.Equal(new[] { 0, 1 }, await firstFeedback.Task.WaitAsync(Limit));
        await goal.CancelAsync();
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.PREEMPTED, result.Status);
        Assert.Equal(ActionStatus.PREEMPTED, goal.Status);
        // setPreempted sends no result field: it reads as an empty result.
        Assert.Empty(result.Result!.sequence);
        Assert.Equal(goal.GoalId, (await server.NextAsync("cancel_received")).Str("goal_id"));
        await server.EndsWithAsync("preempted");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task A_roslibjs_setAborted_reaches_our_client_as_aborted_with_the_partial_sequence()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "abort");
        await using ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client = await ConnectedClientAsync(run);

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal { order = 5 }).GetResultAsync(Limit);

        Assert.Equal(ActionStatus.ABORTED, result.Status);
        Assert.False(result.Succeeded);
        Assert.Equal(new[] { 0, 1 }, result.Result!.sequence);
        await server.EndsWithAsync("aborted");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task The_reference_face_client_succeeds_against_a_roslibjs_server()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "succeed");
        var lines = new ConcurrentQueue<string>();
        FibonacciActionClient client = await ReferenceClientAsync(run, lines.Enqueue);

        client.SendGoal(5);
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.True(outcome.Succeeded);
        Assert.True(client.lastResultSuccess);
        Assert.Equal("SUCCEEDED", client.GetStatusString());
        Assert.Equal(client.GoalId, client.goalStatus.goal_id.id);
        Assert.Equal("0,1,1,2,3,5", client.GetResultString());
        Assert.Contains("Feedback received: 0,1,1,2", lines);
        Assert.Contains("Status: SUCCEEDED", lines);
        Assert.Equal(client.GoalId, (await server.EndsWithAsync("succeeded")).Str("goal_id"));
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task The_reference_face_client_reports_PREEMPTED_after_its_cancel_reaches_a_roslibjs_server()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "preempt");
        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        FibonacciActionClient client = await ReferenceClientAsync(run, line =>
        {
            if (line.StartsWith("Feedback received", StringComparison.Ordinal))
            {
                firstFeedback.TrySetResult(true);
            }
        });

        client.SendGoal(10);
        await firstFeedback.Task.WaitAsync(Limit);
        client.CancelGoal();
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.True(outcome.Canceled);
        Assert.False(client.lastResultSuccess);
        Assert.Equal("PREEMPTED", client.GetStatusString());
        Assert.Equal("0,1", client.GetFeedbackString());
        Assert.Equal(client.GoalId, (await server.NextAsync("cancel_received")).Str("goal_id"));
        await server.EndsWithAsync("preempted");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task The_reference_face_client_reports_ABORTED_and_no_success_after_a_roslibjs_setAborted()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await StartRoslibjsServerAsync(run, "abort");
        FibonacciActionClient client = await ReferenceClientAsync(run, _ => { });

        client.SendGoal(4);
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.False(outcome.Succeeded);
        Assert.False(outcome.Canceled);
        Assert.False(client.lastResultSuccess);
        Assert.Equal("ABORTED", client.GetStatusString());
        Assert.Equal("0,1", client.GetResultString());
        await server.EndsWithAsync("aborted");
        run.AssertBridgeLoggedNoErrors();
    }

    /// <summary>
    /// roslibjs routes status by goal id: every status it reported must carry the id of the goal
    /// it sent, and, once past PENDING, be <paramref name="expected"/> in order, each at most
    /// once (the ones in the middle may be skipped when the server moves faster than it reports);
    /// the last is the result's.
    /// </summary>
    private static void AssertStatusesFollowActionlib(List<JsonElement> events, params byte[] expected)
    {
        string? goalId = events.OfKind("goal_sent").Single().Str("goal_id");
        Assert.StartsWith("goal_", goalId);
        List<JsonElement> statuses = events.OfKind("status").ToList();
        Assert.All(statuses, s => Assert.Equal(goalId, s.Str("goal_id")));
        int[] seen = statuses.Select(s => s.At("status").GetInt32()).SkipWhile(s => s == GoalStatus.PENDING).ToArray();
        int[] positions = seen.Select(s => Array.IndexOf(expected, (byte)s)).ToArray();
        Assert.True(
            positions.All(p => p >= 0) && positions.Zip(positions.Skip(1), (a, b) => a < b).All(x => x) && positions[^1] == expected.Length - 1,
            $"roslibjs reported the statuses {string.Join(", ", seen)}; expected in order, ending with the last: {string.Join(", ", expected)}");
        // roslibjs emits the result's status just before the result.
        Assert.Equal(expected[^1], events[^1].At("status").GetInt32());
    }

    private static Task<ConcurrentQueue<string>> StartFibonacciServerAsync(InteropSession run, TimeSpan step) =>
        run.StartFibonacciServerAsync((socket, log) => new FibonacciActionServer(run.Name, socket, log) { StepDelay = step }.Initialize());

    /// <summary>Runs the roslibjs client to its end and returns its events, the last one the result as it arrived.</summary>
    private static Task<List<JsonElement>> RunRoslibjsClientAsync(InteropSession run, params string[] arguments) =>
        run.RunPeerAsync("ros1-action-client.mjs", "result", new[] { "--server", run.Name }.Concat(arguments).ToArray());

    private static Task<NodePeer> StartRoslibjsServerAsync(InteropSession run, string mode) =>
        run.StartReadyPeerAsync("ros1-simple-action-server.mjs", "--server", run.Name, "--mode", mode);

    private static async Task<ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>> ConnectedClientAsync(InteropSession run)
    {
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await run.ConnectAsync(), run.Name);
        Assert.True(await client.WaitForServerAsync(Limit), "the roslibjs server never published its status");
        return client;
    }

    private static async Task<FibonacciActionClient> ReferenceClientAsync(InteropSession run, Action<string> output)
    {
        var client = new FibonacciActionClient(run.Name, await run.ConnectAsync(), output);
        client.Initialize();
        // roslibjs publishes its status every 500 ms: a goal sent before the first one could be lost.
        Assert.True(await client.Engine!.WaitForServerAsync(Limit), "the roslibjs server never published its status");
        return client;
    }
}

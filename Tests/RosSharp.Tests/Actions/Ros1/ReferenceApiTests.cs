namespace RosSharp.Tests.Actions.Ros1;

using System;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.Tests.Support.Ros1;
using Xunit;
using RosSharp.RosBridgeClient.Actionlib;
using SeedClient = RosSharp.RosBridgeClient.ReferenceSnippets.Ros1.FibonacciActionClient;
using SeedServer = RosSharp.RosBridgeClient.ReferenceSnippets.Ros1.FibonacciActionServer;

[TestKind(Kind.Integration)]
public class ReferenceApiTests(RelayFixture fixture) : IClassFixture<RelayFixture>
{
    [Fact]
    public async Task A_reference_client_and_server_complete_a_goal_with_feedback_and_the_result_in_place_before_the_status()
    {
        (SteppedFibonacciServer server, RecordingFibonacciClient client) = await StartAsync();
        client.fibonacciOrder = 3;

        client.SendGoal();
        for (int k = 1; k <= 2; k++)
        {
            await Eventually.TrueAsync(() => client.FeedbackSeen.Count == k, $"feedback {k} arrives");
            server.Step();
        }

        // Polled as ROS#'s console polls: once the status is terminal, the result must be there.
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.SUCCEEDED, "the goal succeeds");
        Assert.Equal(new[] { 0, 1, 1, 2 }, client.Action.action_result.result.sequence);
        Assert.True(client.lastResultSuccess);
        Assert.NotEqual("", client.goalStatus.goal_id.id);
        Assert.Equal(client.Action.action_goal.goal_id.id, client.goalStatus.goal_id.id);
        Assert.Equal(client.goalStatus.goal_id.id, client.Action.action_result.status.goal_id.id);
        Assert.Equal(new[] { new[] { 0, 1 }, new[] { 0, 1, 1 } }, client.FeedbackSeen);
        await Eventually.TrueAsync(() => client.Events.Any(e => e.StartsWith("result", StringComparison.Ordinal)), "the result hook runs");
        Assert.Equal($"result {client.goalStatus.goal_id.id} SUCCEEDED True 0,1,1,2", client.Events.Last());
        await AssertHooksAsync(server, "Received 3", "Active", "Succeeded");
        Assert.Equal(ActionStatus.SUCCEEDED, server.GetStatus());
    }

    [Fact]
    public async Task Canceling_from_the_reference_client_preempts_the_goal_whose_partial_result_is_published_once()
    {
        (SteppedFibonacciServer server, RecordingFibonacciClient client, ActionlibPeer observer) = await StartWithObserverAsync();
        client.fibonacciOrder = 5;

        client.SendGoal();
        await Eventually.TrueAsync(() => client.FeedbackSeen.Count == 1, "the first feedback arrives");
        client.CancelGoal();
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.PREEMPTED, "the goal is preempted");
        string canceledId = client.goalStatus.goal_id.id;
        // Results leave in order: once a later goal's has arrived, a second one for the first would have too.
        client.fibonacciOrder = 0;
        client.SendGoal();
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.REJECTED, "the marker goal is rejected");
        await observer.WaitForResultAsync(client.goalStatus.goal_id.id);

        Assert.Equal(new[] { 0, 1 }, observer.ResultOf(canceledId)!.result.sequence);
        Assert.Single(observer.Results, r => r.status.goal_id.id == canceledId);
        Assert.False(client.lastResultSuccess);
        await AssertHooksAsync(server, "Received 5", "Active", "Preempting", "Canceled", "Received 0", "Rejected");
    }

    [Fact]
    public async Task An_aborted_goal_ends_at_the_client_though_the_servers_hook_is_empty()
    {
        (_, RecordingFibonacciClient client) = await StartAsync();
        client.fibonacciOrder = SteppedFibonacciServer.AbortingOrder;

        client.SendGoal();
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.ABORTED, "the goal is aborted");

        Assert.Equal("the order is too large", client.goalStatus.text);
        Assert.Equal(new[] { 0 }, client.Action.action_result.result.sequence);
        Assert.False(client.lastResultSuccess);
    }

    [Fact]
    public async Task An_invalid_goal_is_rejected_with_the_servers_text()
    {
        (SteppedFibonacciServer server, RecordingFibonacciClient client) = await StartAsync();
        client.fibonacciOrder = 0;

        client.SendGoal();
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.REJECTED, "the goal is rejected");

        Assert.Equal("the order must be at least 1", client.goalStatus.text);
        await AssertHooksAsync(server, "Received 0", "Rejected");
    }

    [Fact]
    public async Task UpdateAndPublishStatus_moves_by_the_table_without_hooks_and_refuses_what_the_table_forbids()
    {
        (SteppedFibonacciServer server, RecordingFibonacciClient client) = await StartAsync();
        client.fibonacciOrder = SteppedFibonacciServer.DirectStatusOrder;

        client.SendGoal();
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.SUCCEEDED, "the goal succeeds");

        await AssertHooksAsync(server, "Received 77", "Active");
        Assert.Contains(server.Lines, line => line.Contains("no transition leads from ACTIVE to PENDING", StringComparison.Ordinal));
    }

    [Fact]
    public async Task A_newer_goal_preempts_the_current_one_and_the_client_hears_only_the_newer_goal()
    {
        (SteppedFibonacciServer server, RecordingFibonacciClient client) = await StartAsync();
        client.fibonacciOrder = 5;
        client.SendGoal();
        await Eventually.TrueAsync(() => client.FeedbackSeen.Count == 1, "the first goal's feedback arrives");
        string firstId = client.Action.action_goal.goal_id.id;

        client.fibonacciOrder = 2;
        client.SendGoal();
        int seenBefore = client.Events.Count;
        string secondId = client.Action.action_goal.goal_id.id;
        await Eventually.TrueAsync(() => client.FeedbackSeen.Count == 2, "the second goal's feedback arrives");
        server.Step();
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.SUCCEEDED, "the second goal succeeds");

        Assert.NotEqual(firstId, secondId);
        Assert.Equal(secondId, client.goalStatus.goal_id.id);
        Assert.Equal(new[] { 0, 1, 1 }, client.Action.action_result.result.sequence);
        Assert.DoesNotContain(client.Events.Skip(seenBefore), e => e.Contains(firstId, StringComparison.Ordinal));
        await AssertHooksAsync(server, "Received 5", "Active", "Preempting", "Canceled", "Received 2", "Active", "Succeeded");
    }

    [Fact]
    public async Task A_cancel_for_a_goal_still_waiting_its_turn_recalls_it_without_OnGoalReceived()
    {
        (SteppedFibonacciServer server, _, ActionlibPeer peer) = await StartWithObserverAsync();
        server.JoinOnPreempt = false;
        DateTime t = DateTime.UtcNow;

        peer.SendGoal("current", ActionlibPeer.Stamp(t), 5);
        await peer.WaitForStatusAsync("current", GoalStatus.ACTIVE);
        peer.SendGoal("waiting", ActionlibPeer.Stamp(t.AddSeconds(1)), 5);
        await peer.WaitForStatusAsync("waiting", GoalStatus.PENDING);
        await peer.WaitForStatusAsync("current", GoalStatus.PREEMPTING);
        peer.Cancel("waiting", ActionlibPeer.Stamp(DateTime.UnixEpoch));
        var recalled = await peer.WaitForResultAsync("waiting");
        server.StopWorker();
        var preempted = await peer.WaitForResultAsync("current");

        Assert.Equal(GoalStatus.RECALLED, recalled.status.status);
        Assert.Equal(GoalStatus.PREEMPTED, preempted.status.status);
        await AssertHooksAsync(server, "Received 5", "Active", "Preempting", "Canceled");
    }

    [Fact]
    public async Task SendGoal_initializes_a_client_whose_Initialize_was_never_called()
    {
        string name = RelayFixture.UniqueActionName("lazy");
        var server = new SteppedFibonacciServer(name, await fixture.ConnectAsync());
        server.Initialize();
        // As ROS#'s ROS 1 console does: construct, set the order, send.
        var client = new RecordingFibonacciClient(name, await fixture.ConnectAsync()) { fibonacciOrder = 1 };

        Assert.Null(client.Engine);
        client.SendGoal();
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.SUCCEEDED, "the goal succeeds");

        Assert.NotNull(client.Engine);
        Assert.Equal(new[] { 0, 1 }, client.Action.action_result.result.sequence);
    }

    [Fact]
    public async Task Before_any_goal_the_reference_server_reports_no_goal()
    {
        var server = new SteppedFibonacciServer(RelayFixture.UniqueActionName("idle"), await fixture.ConnectAsync());

        server.PublishStatus();

        Assert.Equal(ActionStatus.NO_GOAL, server.GetStatus());
    }

    [Fact]
    public async Task The_seeds_client_and_server_complete_a_goal()
    {
        string name = RelayFixture.UniqueActionName("seed");
        var server = new SeedServer(name, await fixture.ConnectAsync(), line => fixture.LogLines.Enqueue(line));
        server.Initialize();
        var client = new SeedClient(name, await fixture.ConnectAsync());
        await HearServerAsync(client);

        client.fibonacciOrder = 2;
        client.SendGoal();
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.SUCCEEDED, "the goal succeeds");

        Assert.Equal("0,1,1", client.GetResultString());
        Assert.Equal("SUCCEEDED", client.GetStatusString());
        server.Terminate();
    }

    [Fact]
    public async Task The_seeds_client_cancels_a_seed_servers_goal_which_ends_preempted_with_its_partial_result()
    {
        string name = RelayFixture.UniqueActionName("seed_cancel");
        var server = new SeedServer(name, await fixture.ConnectAsync(), line => fixture.LogLines.Enqueue(line));
        server.Initialize();
        var client = new SeedClient(name, await fixture.ConnectAsync());
        await HearServerAsync(client);

        client.fibonacciOrder = 20;
        client.SendGoal();
        await Eventually.TrueAsync(() => client.GetFeedbackString().Length > 0, "feedback arrives");
        client.CancelGoal();
        await Eventually.TrueAsync(() => client.goalStatus.status == GoalStatus.PREEMPTED, "the goal is preempted");

        Assert.StartsWith("0,1", client.GetResultString(), StringComparison.Ordinal);
        Assert.Equal("PREEMPTED", client.GetStatusString());
        server.Terminate();
    }

    /// <summary>Checks the hooks once as many as expected have run: a hook may run just after the message the test saw.</summary>
    private static async Task AssertHooksAsync(SteppedFibonacciServer server, params string[] expected)
    {
        await Eventually.TrueAsync(() => server.Hooks.Count >= expected.Length, $"{expected.Length} hooks have run");
        Assert.Equal(expected, server.Hooks);
    }

    private async Task<(SteppedFibonacciServer Server, RecordingFibonacciClient Client)> StartAsync()
    {
        (SteppedFibonacciServer server, RecordingFibonacciClient client, _) = await StartWithObserverAsync();
        return (server, client);
    }

    private async Task<(SteppedFibonacciServer Server, RecordingFibonacciClient Client, ActionlibPeer Observer)> StartWithObserverAsync()
    {
        string name = RelayFixture.UniqueActionName("reference");
        var server = new SteppedFibonacciServer(name, await fixture.ConnectAsync());
        server.Initialize();
        ActionlibPeer observer = await ActionlibPeer.ConnectAsync(fixture, name);
        await observer.WaitForServerAsync();
        var client = new RecordingFibonacciClient(name, await fixture.ConnectAsync());
        await HearServerAsync(client);
        return (server, client, observer);
    }

    /// <summary>
    /// Lets the client hear the server before the test sends: a goal that hears no server within a
    /// second ends LOST, and a loaded test machine must not turn that into a failure here.
    /// </summary>
    private static async Task HearServerAsync<TAction, TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback>(
        ActionClient<TAction, TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback> client)
        where TAction : RosSharp.RosBridgeClient.MessageTypes.Actionlib.Action<TActionGoal, TActionResult, TActionFeedback, TGoal, TResult, TFeedback>
        where TActionGoal : ActionGoal<TGoal>, new()
        where TActionResult : ActionResult<TResult>, new()
        where TActionFeedback : ActionFeedback<TFeedback>, new()
        where TGoal : RosSharp.RosBridgeClient.Message, new()
        where TResult : RosSharp.RosBridgeClient.Message, new()
        where TFeedback : RosSharp.RosBridgeClient.Message, new()
    {
        client.Initialize();
        Assert.True(await client.Engine!.WaitForServerAsync(TimeSpan.FromSeconds(10)), "the client hears the server");
    }
}

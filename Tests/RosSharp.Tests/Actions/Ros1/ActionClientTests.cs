namespace RosSharp.Tests.Actions.Ros1;

using System;
using System.Collections.Concurrent;
using System.Diagnostics;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.Tests.Support.Ros1;
using Xunit;
using RosSharp.RosBridgeClient.Actionlib;
using static RosSharp.Tests.Support.Ros1.FibonacciActions;

[TestKind(Kind.Integration)]
public class ActionClientTests(RelayFixture fixture) : IClassFixture<RelayFixture>
{
    [Fact]
    public async Task A_goal_with_no_server_ends_lost_within_about_a_second_and_says_why()
    {
        string name = RelayFixture.UniqueActionName("nobody");
        var client = Client(await fixture.ConnectAsync(), name);
        var clock = Stopwatch.StartNew();

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal { order = 1 }).Result.Within("the goal to end", TimeSpan.FromSeconds(3));

        Assert.Equal(ActionStatus.LOST, result.Status);
        Assert.Equal($"no action server is publishing on {name}/status", result.StatusText);
        Assert.InRange(clock.Elapsed, TimeSpan.FromSeconds(0.9), TimeSpan.FromSeconds(2.5));
        Assert.Equal(0, client.ActiveGoals);
    }

    [Fact]
    public async Task The_server_timeout_is_settable()
    {
        var client = Client(await fixture.ConnectAsync(), RelayFixture.UniqueActionName("nobody"), TimeSpan.FromMilliseconds(200));
        var clock = Stopwatch.StartNew();

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal()).Result.Within("the goal to end");

        Assert.Equal(ActionStatus.LOST, result.Status);
        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(0.9), $"lost after {clock.Elapsed.TotalMilliseconds} ms");
        Assert.Throws<ArgumentOutOfRangeException>(() => client.ServerTimeout = TimeSpan.Zero);
    }

    [Fact]
    public async Task Live_goals_end_lost_with_the_reason_when_the_socket_closes()
    {
        string name = RelayFixture.UniqueActionName("closing");
        var server = Server(await fixture.ConnectAsync(), name, WaitForCancelAsync);
        var socket = await fixture.ConnectAsync();
        var client = Client(socket, name);
        Assert.True(await client.WaitForServerAsync(Bound));
        var handle = await client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Eventually.TrueAsync(() => handle.Status == ActionStatus.ACTIVE, "the goal is active");

        await socket.CloseAsync();
        GoalResult<FibonacciResult> result = await handle.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.LOST, result.Status);
        Assert.Contains("closed", result.StatusText, StringComparison.Ordinal);
        await server.StopAsync();
    }

    [Fact]
    public async Task Statuses_feedback_and_results_reach_only_the_goal_whose_id_they_carry()
    {
        var (server, client) = await AgainstPeerAsync("by_id");
        var feedback = new ConcurrentQueue<int[]>();

        var handle = client.SendGoal(new FibonacciGoal { order = 4 }, onFeedback: f => feedback.Enqueue(f.sequence));
        GoalID mine = await ReceivedAsync(server, handle);
        var other = new GoalID { id = "someone_else", stamp = mine.stamp };
        // The other goal is the array's last entry: a client reading "the last entry" would take its status.
        server.PublishStatus(Status(mine, GoalStatus.ACTIVE), Status(other, GoalStatus.PREEMPTING));
        await Eventually.TrueAsync(() => handle.Status == ActionStatus.ACTIVE, "the goal is active");
        server.PublishFeedback(Status(other, GoalStatus.ACTIVE), new FibonacciFeedback { sequence = new[] { 9 } });
        server.PublishResult(Status(other, GoalStatus.SUCCEEDED), new FibonacciResult { sequence = new[] { 9 } });
        server.PublishFeedback(Status(mine, GoalStatus.ACTIVE), new FibonacciFeedback { sequence = new[] { 1 } });
        await Eventually.TrueAsync(() => !feedback.IsEmpty, "the goal's feedback arrives");
        server.PublishResult(Status(mine, GoalStatus.SUCCEEDED), new FibonacciResult { sequence = new[] { 1, 2 } });
        GoalResult<FibonacciResult> result = await handle.GetResultAsync(Bound);

        Assert.NotEqual("", mine.id);
        Assert.NotEqual(0u, mine.stamp.secs);
        Assert.Equal(handle.GoalId, mine.id);
        Assert.Equal(ActionStatus.SUCCEEDED, result.Status);
        Assert.Equal(new[] { 1, 2 }, result.Result!.sequence);
        Assert.Equal(new[] { new[] { 1 } }, feedback);
    }

    [Fact]
    public async Task A_result_with_a_status_outside_goal_status_codes_ends_the_goal_lost_with_a_text_naming_it()
    {
        var (server, client) = await AgainstPeerAsync("odd_result_status");

        var handle = client.SendGoal(new FibonacciGoal { order = 2 });
        GoalID mine = await ReceivedAsync(server, handle);
        server.PublishResult(Status(mine, 99), new FibonacciResult { sequence = new[] { 1 } });
        GoalResult<FibonacciResult> result = await handle.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.LOST, result.Status);
        Assert.Equal("the server ended the goal with the status 99, which is no actionlib_msgs/GoalStatus code (0 to 9)", result.StatusText);
    }

    [Fact]
    public async Task A_late_older_status_does_not_move_a_goal_backwards()
    {
        var (server, client) = await AgainstPeerAsync("late_status");

        var first = client.SendGoal(new FibonacciGoal { order = 1 });
        var second = client.SendGoal(new FibonacciGoal { order = 2 });
        GoalID a = await ReceivedAsync(server, first);
        GoalID b = await ReceivedAsync(server, second);
        server.PublishStatus(Status(a, GoalStatus.PREEMPTING), Status(b, GoalStatus.PENDING));
        server.PublishStatus(Status(a, GoalStatus.ACTIVE), Status(b, GoalStatus.ACTIVE));
        // The second array has been taken in once the second goal shows its part of it.
        await Eventually.TrueAsync(() => second.Status == ActionStatus.ACTIVE, "the second array is handled");

        Assert.Equal(ActionStatus.PREEMPTING, first.Status);
    }

    [Fact]
    public async Task A_goal_the_server_stops_listing_ends_lost()
    {
        var (server, client) = await AgainstPeerAsync("forgotten");

        var handle = client.SendGoal(new FibonacciGoal { order = 1 });
        GoalID mine = await ReceivedAsync(server, handle);
        server.PublishStatus(Status(mine, GoalStatus.ACTIVE));
        await Eventually.TrueAsync(() => handle.Status == ActionStatus.ACTIVE, "the goal is active");
        // Short only now, so a slow start cannot lose the goal before it was listed.
        client.ServerTimeout = TimeSpan.FromMilliseconds(300);
        // A restarted server: it publishes its status, without the goal.
        await AnnounceUntilAsync(server, () => handle.Result.IsCompleted);
        GoalResult<FibonacciResult> result = await handle.Result;

        Assert.Equal(ActionStatus.LOST, result.Status);
        Assert.Contains($"no longer lists goal {mine.id}", result.StatusText, StringComparison.Ordinal);
    }

    [Fact]
    public async Task Canceling_a_goal_sends_its_id_with_a_zero_stamp()
    {
        var (server, client) = await AgainstPeerAsync("cancel_wire");

        var handle = client.SendGoal(new FibonacciGoal { order = 1 });
        await ReceivedAsync(server, handle);
        await handle.CancelAsync();
        client.CancelAllGoals();
        await Eventually.TrueAsync(() => server.Cancels.Count == 2, "both cancels arrive");

        GoalID[] sent = server.Cancels.ToArray();
        Assert.Equal(handle.GoalId, sent[0].id);
        Assert.Equal(0u, sent[0].stamp.secs);
        Assert.Equal(0u, sent[0].stamp.nsecs);
        Assert.Equal("", sent[1].id);
        Assert.Equal(0u, sent[1].stamp.secs);
    }

    [Fact]
    public async Task A_goal_canceled_before_any_server_was_heard_ends_recalled_without_being_sent()
    {
        var (listener, client) = await AgainstPeerAsync("unsent");

        var handle = client.SendGoal(new FibonacciGoal { order = 1 });
        await handle.CancelAsync();
        GoalResult<FibonacciResult> result = await handle.GetResultAsync(Bound);
        // Announcing a server now must not send the canceled goal after all.
        listener.PublishStatus();
        var marker = client.SendGoal(new FibonacciGoal { order = 2 });
        await ReceivedAsync(listener, marker);

        Assert.Equal(ActionStatus.RECALLED, result.Status);
        Assert.Equal(marker.GoalId, listener.Goals.Single().goal_id.id);
    }

    [Fact]
    public async Task Disposing_the_client_ends_its_goals_lost()
    {
        string name = RelayFixture.UniqueActionName("disposed");
        var client = Client(await fixture.ConnectAsync(), name);
        var handle = client.SendGoal(new FibonacciGoal { order = 1 });

        client.Dispose();
        GoalResult<FibonacciResult> result = await handle.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.LOST, result.Status);
        Assert.Equal("the action client was disposed", result.StatusText);
        Assert.Throws<ObjectDisposedException>(() => client.SendGoal(new FibonacciGoal()));
    }

    [Fact]
    public async Task Waiting_for_a_server_that_never_speaks_times_out_false()
    {
        var client = Client(await fixture.ConnectAsync(), RelayFixture.UniqueActionName("silent"));
        var clock = Stopwatch.StartNew();

        Assert.False(await client.WaitForServerAsync(TimeSpan.FromMilliseconds(200)));
        Assert.InRange(clock.Elapsed, TimeSpan.FromMilliseconds(190), TimeSpan.FromSeconds(3));
        Assert.False(client.IsServerConnected);
    }

    [Fact]
    public async Task Waiting_ends_with_the_connection_error_when_the_socket_closes_meanwhile()
    {
        var socket = await fixture.ConnectAsync();
        var client = Client(socket, RelayFixture.UniqueActionName("closing"));
        Task<bool> waiting = client.WaitForServerAsync(Bound);
        var clock = Stopwatch.StartNew();

        await socket.CloseAsync();

        await Assert.ThrowsAsync<RosSharp.RosBridgeClient.RosConnectionException>(() => waiting.Within("the wait to end"));
        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(5), $"ended after {clock.Elapsed.TotalMilliseconds} ms, not when the socket closed");
    }

    [Fact]
    public async Task Waiting_for_a_running_server_is_true_once_its_status_arrives()
    {
        string name = RelayFixture.UniqueActionName("present");
        var client = Client(await fixture.ConnectAsync(), name);
        Task<bool> waiting = client.WaitForServerAsync(Bound);
        Server(await fixture.ConnectAsync(), name, WaitForCancelAsync);

        Assert.True(await waiting.Within("the wait for the server"));
        Assert.True(client.IsServerConnected);
    }

    [Fact]
    public async Task GetResultAsync_throws_RosTimeoutException_when_the_goal_outlasts_the_wait()
    {
        string name = RelayFixture.UniqueActionName("slow");
        var server = Server(await fixture.ConnectAsync(), name, WaitForCancelAsync);
        var client = Client(await fixture.ConnectAsync(), name);
        Assert.True(await client.WaitForServerAsync(Bound));
        var handle = await client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Eventually.TrueAsync(() => handle.Status == ActionStatus.ACTIVE, "the goal is active");

        await Assert.ThrowsAsync<RosSharp.RosBridgeClient.RosTimeoutException>(() => handle.GetResultAsync(TimeSpan.FromMilliseconds(100)));
        await handle.CancelAsync();
        Assert.Equal(ActionStatus.PREEMPTED, (await handle.GetResultAsync(Bound)).Status);
    }

    private static GoalStatus Status(GoalID id, byte status) => new() { goal_id = id, status = status };

    /// <summary>A client whose server is a bare peer the test drives; the client waits long for it, as timing is not the point.</summary>
    private async Task<(ActionlibPeer Server, ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> Client)> AgainstPeerAsync(string what)
    {
        string name = RelayFixture.UniqueActionName(what);
        ActionlibPeer server = await ActionlibPeer.ConnectAsync(fixture, name);
        return (server, Client(await fixture.ConnectAsync(), name, Bound));
    }

    /// <summary>Announces the peer until <paramref name="goal"/> has reached it; its goal id as the peer received it.</summary>
    private static async Task<GoalID> ReceivedAsync(ActionlibPeer server, GoalHandle<FibonacciFeedback, FibonacciResult> goal)
    {
        await AnnounceUntilAsync(server, () => server.Goals.Any(g => g.goal_id.id == goal.GoalId));
        return server.Goals.Single(g => g.goal_id.id == goal.GoalId).goal_id;
    }

    /// <summary>Plays a server that is there: publishes an (empty) status array until <paramref name="done"/>.</summary>
    private static async Task AnnounceUntilAsync(ActionlibPeer server, Func<bool> done)
    {
        var clock = Stopwatch.StartNew();
        while (!done())
        {
            Assert.True(clock.Elapsed < Bound, "timed out announcing the server");
            server.PublishStatus();
            await Task.Delay(50);
        }
    }
}

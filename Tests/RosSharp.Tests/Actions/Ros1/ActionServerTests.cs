namespace RosSharp.Tests.Actions.Ros1;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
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
public class ActionServerTests(RelayFixture fixture) : IClassFixture<RelayFixture>
{
    [Fact]
    public async Task A_goal_succeeds_and_its_feedback_reaches_its_handle()
    {
        var feedbackSeen = new TaskCompletionSource();
        var (_, client) = await StartAsync(async goal =>
        {
            goal.PublishFeedback(Feedback(0, 1));
            goal.PublishFeedback(Feedback(0, 1, 1));
            await feedbackSeen.Task.WaitAsync(Bound);
            return Result(0, 1, 1, 2);
        });

        var handle = await client.SendGoalAsync(new FibonacciGoal { order = 3 });
        Task<List<int[]>> reading = Task.Run(async () =>
        {
            var seen = new List<int[]>();
            await foreach (FibonacciFeedback feedback in handle.ReadFeedbackAsync())
            {
                seen.Add(feedback.sequence);
                if (seen.Count == 2)
                {
                    feedbackSeen.TrySetResult();
                }
            }

            return seen;
        });
        GoalResult<FibonacciResult> result = await handle.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.SUCCEEDED, result.Status);
        Assert.True(result.Succeeded);
        Assert.Equal(new[] { 0, 1, 1, 2 }, result.Result!.sequence);
        Assert.Equal(ActionStatus.SUCCEEDED, handle.Status);
        Assert.Equal(new[] { new[] { 0, 1 }, new[] { 0, 1, 1 } }, await reading.Within("the feedback stream to end"));
    }

    [Fact]
    public async Task Canceling_midway_ends_the_goal_preempted_with_the_partial_result()
    {
        var (_, client) = await StartAsync(async goal =>
        {
            goal.PublishFeedback(Feedback(0, 1));
            try
            {
                await Task.Delay(Bound * 3, goal.CancellationToken);
            }
            catch (OperationCanceledException)
            {
                // Canceled: return what there is.
            }

            return Result(0, 1);
        });
        var firstFeedback = new TaskCompletionSource();

        var handle = client.SendGoal(new FibonacciGoal { order = 9 }, onFeedback: _ => firstFeedback.TrySetResult());
        await firstFeedback.Task.WaitAsync(Bound);
        await handle.CancelAsync();
        GoalResult<FibonacciResult> result = await handle.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.PREEMPTED, result.Status);
        Assert.Equal(new[] { 0, 1 }, result.Result!.sequence);
        Assert.False(result.Succeeded);
    }

    [Fact]
    public async Task Throwing_OperationCanceledException_after_a_cancel_ends_the_goal_preempted()
    {
        var started = new TaskCompletionSource();
        var (_, client) = await StartAsync(async goal =>
        {
            started.TrySetResult();
            await Task.Delay(Bound * 3, goal.CancellationToken);
            return Result(1);
        });

        var handle = client.SendGoal(new FibonacciGoal { order = 2 });
        await started.Task.WaitAsync(Bound);
        await handle.CancelAsync();
        GoalResult<FibonacciResult> result = await handle.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.PREEMPTED, result.Status);
        Assert.Empty(result.Result!.sequence);
    }

    [Fact]
    public async Task A_handler_that_throws_aborts_its_goal_with_the_message()
    {
        var (_, client) = await StartAsync(_ => throw new InvalidOperationException("the arm is stuck"));

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal { order = 2 }).GetResultAsync(Bound);

        Assert.Equal(ActionStatus.ABORTED, result.Status);
        Assert.Equal("the arm is stuck", result.StatusText);
    }

    [Fact]
    public async Task A_goal_the_validator_refuses_ends_rejected_with_its_text_and_never_runs()
    {
        int runs = 0;
        var (_, client) = await StartAsync(
            _ =>
            {
                Interlocked.Increment(ref runs);
                return Task.FromResult(Result());
            },
            validate: goal => goal.order < 1 ? "the order must be at least 1" : null);

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal { order = 0 }).GetResultAsync(Bound);

        Assert.Equal(ActionStatus.REJECTED, result.Status);
        Assert.Equal("the order must be at least 1", result.StatusText);
        Assert.Equal(0, Volatile.Read(ref runs));
    }

    [Fact]
    public async Task Two_goals_at_once_get_their_own_feedback_and_results_by_id()
    {
        var feedbackSeen = new ConcurrentDictionary<int, TaskCompletionSource>();
        TaskCompletionSource SeenFor(int order) => feedbackSeen.GetOrAdd(order, _ => new TaskCompletionSource());
        int running = 0;
        var bothRunning = new TaskCompletionSource();
        var (_, client) = await StartAsync(async goal =>
        {
            if (Interlocked.Increment(ref running) == 2)
            {
                bothRunning.TrySetResult();
            }

            // Neither ends before both run: they are truly concurrent.
            await bothRunning.Task.WaitAsync(Bound);
            goal.PublishFeedback(Feedback(goal.Goal.order));
            await SeenFor(goal.Goal.order).Task.WaitAsync(Bound);
            return Result(goal.Goal.order * 10);
        });
        var feedbackOf = new ConcurrentDictionary<int, ConcurrentQueue<int[]>>();
        GoalHandle<FibonacciFeedback, FibonacciResult> Send(int order) =>
            client.SendGoal(new FibonacciGoal { order = order }, onFeedback: feedback =>
            {
                feedbackOf.GetOrAdd(order, _ => new ConcurrentQueue<int[]>()).Enqueue(feedback.sequence);
                SeenFor(order).TrySetResult();
            });

        var first = Send(1);
        var second = Send(2);
        GoalResult<FibonacciResult>[] results = await Task.WhenAll(first.GetResultAsync(Bound), second.GetResultAsync(Bound));

        Assert.NotEqual(first.GoalId, second.GoalId);
        Assert.Equal(new[] { 10 }, results[0].Result!.sequence);
        Assert.Equal(new[] { 20 }, results[1].Result!.sequence);
        Assert.Equal(new[] { new[] { 1 } }, feedbackOf[1]);
        Assert.Equal(new[] { new[] { 2 } }, feedbackOf[2]);
    }

    [Fact]
    public async Task The_status_array_lists_every_goal_with_its_id_stamp_status_and_text_and_results_and_feedback_carry_them()
    {
        var release = new TaskCompletionSource();
        (string name, _) = await StartAsync(async goal =>
        {
            goal.PublishFeedback(Feedback(goal.Goal.order));
            await release.Task.WaitAsync(Bound);
            return Result(goal.Goal.order);
        });
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await peer.WaitForServerAsync();
        DateTime now = DateTime.UtcNow;

        peer.SendGoal("a", ActionlibPeer.Stamp(now), 1);
        peer.SendGoal("b", ActionlibPeer.Stamp(now.AddSeconds(1)), 2);
        await Eventually.TrueAsync(
            () => peer.Statuses.Any(array => array.status_list.Count(s => s.status == GoalStatus.ACTIVE) == 2),
            "one array lists both goals active");
        GoalStatusArray both = peer.Statuses.First(array => array.status_list.Count(s => s.status == GoalStatus.ACTIVE) == 2);
        release.SetResult();
        var resultA = await peer.WaitForResultAsync("a");
        var resultB = await peer.WaitForResultAsync("b");
        await peer.WaitForStatusAsync("b", GoalStatus.SUCCEEDED);

        Assert.Equal(new[] { "a", "b" }, both.status_list.Select(s => s.goal_id.id).OrderBy(id => id));
        Assert.Equal(ActionlibPeer.Stamp(now).nsecs, both.status_list.Single(s => s.goal_id.id == "a").goal_id.stamp.nsecs);
        Assert.Equal(ActionlibPeer.Stamp(now.AddSeconds(1)).secs, both.status_list.Single(s => s.goal_id.id == "b").goal_id.stamp.secs);
        Assert.Equal(GoalStatus.SUCCEEDED, resultA.status.status);
        Assert.Equal(new[] { 1 }, resultA.result.sequence);
        Assert.Equal(GoalStatus.SUCCEEDED, resultB.status.status);
        Assert.Equal(ActionlibPeer.Stamp(now).secs, resultA.status.goal_id.stamp.secs);
        await Eventually.TrueAsync(() => peer.Feedback.Count >= 2, "both goals' feedback arrives");
        Assert.All(peer.Feedback, f => Assert.Equal(GoalStatus.ACTIVE, f.status.status));
        Assert.Equal(new[] { "a:1", "b:2" }, peer.Feedback.Select(f => $"{f.status.goal_id.id}:{f.feedback.sequence.Single()}").OrderBy(x => x));
    }

    [Fact]
    public async Task Ended_goals_drop_from_the_status_array_after_the_retention()
    {
        (string name, _) = await StartAsync(_ => Task.FromResult(Result(1)), ActionServerOptions.Default with { StatusRetention = TimeSpan.FromMilliseconds(300) });
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await peer.WaitForServerAsync();

        peer.SendGoal("brief", ActionlibPeer.Stamp(DateTime.UtcNow), 1);
        await peer.WaitForResultAsync("brief");
        await peer.WaitForStatusAsync("brief", GoalStatus.SUCCEEDED);
        await Eventually.TrueAsync(() => peer.Statuses.Last().status_list.All(s => s.goal_id.id != "brief"), "the ended goal drops from the array");
    }

    [Fact]
    public async Task Ended_goals_stay_listed_with_their_end_while_the_retention_lasts()
    {
        (string name, _) = await StartAsync(_ => Task.FromResult(Result(1)));
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await peer.WaitForServerAsync();

        peer.SendGoal("kept", ActionlibPeer.Stamp(DateTime.UtcNow), 1);
        await peer.WaitForStatusAsync("kept", GoalStatus.SUCCEEDED);
        int listed = peer.Statuses.Count;
        // Counted in arrays, not in time: three periodic arrays (0.6 s) are well inside 5 s.
        await Eventually.TrueAsync(() => peer.Statuses.Count >= listed + 3, "three more arrays arrive");

        Assert.All(peer.Statuses.Skip(listed - 1), array => Assert.Contains(array.status_list, s => s.goal_id.id == "kept" && s.status == GoalStatus.SUCCEEDED));
    }

    [Fact]
    public async Task A_cancel_with_an_empty_id_and_a_zero_stamp_cancels_every_goal_of_every_client()
    {
        var (name, client) = await StartAsync(WaitForCancelAsync);
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await peer.WaitForServerAsync();

        var own = await client.SendGoalAsync(new FibonacciGoal { order = 1 });
        peer.SendGoal("x", ActionlibPeer.Stamp(DateTime.UtcNow), 2);
        peer.SendGoal("y", ActionlibPeer.Stamp(DateTime.UtcNow), 3);
        await peer.WaitForStatusAsync(own.GoalId, GoalStatus.ACTIVE);
        await peer.WaitForStatusAsync("x", GoalStatus.ACTIVE);
        await peer.WaitForStatusAsync("y", GoalStatus.ACTIVE);
        peer.Cancel("", ActionlibPeer.Stamp(DateTime.UnixEpoch));

        Assert.Equal(ActionStatus.PREEMPTED, (await own.GetResultAsync(Bound)).Status);
        Assert.Equal(GoalStatus.PREEMPTED, (await peer.WaitForResultAsync("x")).status.status);
        Assert.Equal(GoalStatus.PREEMPTED, (await peer.WaitForResultAsync("y")).status.status);
    }

    [Fact]
    public async Task A_cancel_by_stamp_cancels_goals_stamped_at_or_before_it_and_such_goals_arriving_later()
    {
        int runs = 0;
        (string name, _) = await StartAsync(goal =>
        {
            Interlocked.Increment(ref runs);
            return WaitForCancelAsync(goal);
        });
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await peer.WaitForServerAsync();
        DateTime t = DateTime.UtcNow;

        peer.SendGoal("at", ActionlibPeer.Stamp(t), 1);
        peer.SendGoal("after", ActionlibPeer.Stamp(t.AddSeconds(2)), 2);
        await peer.WaitForStatusAsync("at", GoalStatus.ACTIVE);
        await peer.WaitForStatusAsync("after", GoalStatus.ACTIVE);
        peer.Cancel("", ActionlibPeer.Stamp(t));
        var canceled = await peer.WaitForResultAsync("at");
        peer.SendGoal("late_but_older", ActionlibPeer.Stamp(t.AddSeconds(-1)), 3);
        var recalled = await peer.WaitForResultAsync("late_but_older");
        peer.SendGoal("newer", ActionlibPeer.Stamp(t.AddSeconds(3)), 4);
        await peer.WaitForStatusAsync("newer", GoalStatus.ACTIVE);

        Assert.Equal(GoalStatus.PREEMPTED, canceled.status.status);
        Assert.Equal(GoalStatus.ACTIVE, peer.LatestStatusOf("after")!.status);
        Assert.Null(peer.ResultOf("after"));
        Assert.Equal(GoalStatus.RECALLED, recalled.status.status);
        Assert.Contains("stamped at or before", recalled.status.text, StringComparison.Ordinal);
        Assert.Equal(3, Volatile.Read(ref runs));
        peer.Cancel("", ActionlibPeer.Stamp(DateTime.UnixEpoch));
    }

    [Fact]
    public async Task A_cancel_that_arrives_before_its_goal_recalls_the_goal_without_running_it()
    {
        int runs = 0;
        (string name, _) = await StartAsync(_ =>
        {
            Interlocked.Increment(ref runs);
            return Task.FromResult(Result(1));
        });
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await peer.WaitForServerAsync();

        peer.Cancel("early", ActionlibPeer.Stamp(DateTime.UnixEpoch));
        await peer.WaitForStatusAsync("early", GoalStatus.RECALLING);
        peer.SendGoal("early", ActionlibPeer.Stamp(DateTime.UtcNow), 1);
        var result = await peer.WaitForResultAsync("early");

        Assert.Equal(GoalStatus.RECALLED, result.status.status);
        Assert.Equal(0, Volatile.Read(ref runs));
    }

    [Fact]
    public async Task A_goal_without_an_id_gets_one_from_the_server_and_a_zero_stamp_becomes_now()
    {
        (string name, _) = await StartAsync(_ => Task.FromResult(Result(1)));
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await peer.WaitForServerAsync();
        DateTime before = DateTime.UtcNow;

        peer.SendGoal("", ActionlibPeer.Stamp(DateTime.UnixEpoch), 1);
        await Eventually.TrueAsync(() => !peer.Results.IsEmpty, "a result arrives");
        var result = peer.Results.Single();

        Assert.NotEqual("", result.status.goal_id.id);
        Assert.InRange((long)result.status.goal_id.stamp.secs, ActionlibPeer.Stamp(before).secs, ActionlibPeer.Stamp(DateTime.UtcNow).secs);
        Assert.Equal(GoalStatus.SUCCEEDED, result.status.status);
    }

    [Fact]
    public async Task A_goal_whose_id_is_already_tracked_is_ignored()
    {
        var runs = new ConcurrentQueue<int>();
        var release = new TaskCompletionSource();
        (string name, _) = await StartAsync(async goal =>
        {
            runs.Enqueue(goal.Goal.order);
            await release.Task.WaitAsync(Bound);
            return Result(goal.Goal.order);
        });
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await peer.WaitForServerAsync();

        peer.SendGoal("twice", ActionlibPeer.Stamp(DateTime.UtcNow), 1);
        peer.SendGoal("twice", ActionlibPeer.Stamp(DateTime.UtcNow), 2);
        // Goals are handled in order, so once this one runs the duplicate has been seen.
        peer.SendGoal("marker", ActionlibPeer.Stamp(DateTime.UtcNow), 3);
        await peer.WaitForStatusAsync("marker", GoalStatus.ACTIVE);
        release.SetResult();
        var result = await peer.WaitForResultAsync("twice");

        Assert.Equal(new[] { 1, 3 }, runs.OrderBy(x => x));
        Assert.Equal(new[] { 1 }, result.result.sequence);
    }

    [Fact]
    public async Task A_refused_transition_changes_nothing_and_is_logged()
    {
        var refusals = new TaskCompletionSource<(bool Accepted, bool Rejected, ActionStatus After)>();
        var (name, client) = await StartAsync(goal =>
        {
            bool accepted = goal.SetAccepted("again");
            bool rejected = goal.SetRejected("too late");
            refusals.SetResult((accepted, rejected, goal.Status));
            return Task.FromResult(Result(5));
        });

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal { order = 1 }).GetResultAsync(Bound);
        var (accepted, rejected, after) = await refusals.Task.WaitAsync(Bound);

        Assert.False(accepted);
        Assert.False(rejected);
        Assert.Equal(ActionStatus.ACTIVE, after);
        Assert.Equal(ActionStatus.SUCCEEDED, result.Status);
        Assert.True(fixture.Logged($"of {name}: Accept refused in state ACTIVE"));
        Assert.True(fixture.Logged($"of {name}: Reject refused in state ACTIVE"));
    }

    [Fact]
    public async Task Stopping_the_server_aborts_its_goals_and_tells_their_clients_why()
    {
        var started = new TaskCompletionSource();
        var (server, client, _) = await fixture.StartAsync("stopping", goal =>
        {
            started.TrySetResult();
            return WaitForCancelAsync(goal);
        });

        var handle = client.SendGoal(new FibonacciGoal { order = 1 });
        await started.Task.WaitAsync(Bound);
        await server.StopAsync();
        GoalResult<FibonacciResult> result = await handle.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.ABORTED, result.Status);
        Assert.Equal("the action server stopped", result.StatusText);
        Assert.Equal(0, server.ActiveGoals);
    }

    [Fact]
    public async Task Starting_a_stopped_server_is_refused_with_a_clear_error()
    {
        var (server, _, _) = await fixture.StartAsync("restart", _ => Task.FromResult(new FibonacciResult()));
        await server.StopAsync();

        var refused = Assert.Throws<ObjectDisposedException>(server.Start);
        Assert.Contains("was stopped; create a new one", refused.Message, StringComparison.Ordinal);
    }

    [Fact]
    public async Task Canceling_goals_at_and_before_a_time_from_the_client_spares_later_ones()
    {
        var (_, client) = await StartAsync(WaitForCancelAsync);

        var earlier = await client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Eventually.TrueAsync(() => DateTime.UtcNow > earlier.Stamp, "the clock moves past the first stamp");
        var later = await client.SendGoalAsync(new FibonacciGoal { order = 2 });
        await Eventually.TrueAsync(() => earlier.Status == ActionStatus.ACTIVE && later.Status == ActionStatus.ACTIVE, "both goals are active");
        client.CancelGoalsAtAndBefore(earlier.Stamp!.Value);
        GoalResult<FibonacciResult> canceled = await earlier.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.PREEMPTED, canceled.Status);
        Assert.False(later.Result.IsCompleted);
        await later.CancelAsync();
        Assert.Equal(ActionStatus.PREEMPTED, (await later.GetResultAsync(Bound)).Status);
    }

    private async Task<(string Name, ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> Client)> StartAsync(
        Func<GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>, Task<FibonacciResult>> execute,
        ActionServerOptions? options = null,
        Func<FibonacciGoal, string?>? validate = null)
    {
        var (_, client, name) = await fixture.StartAsync("server", execute, options, validate);
        return (name, client);
    }
}

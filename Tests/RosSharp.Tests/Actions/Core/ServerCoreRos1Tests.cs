namespace RosSharp.Tests.Actions.Core;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.Actionlib;
using Xunit;
using Harness = ServerHarness<RosSharp.RosBridgeClient.Actionlib.ActionStatus, RosSharp.RosBridgeClient.Actions.Ros1.GoalEvent>;

/// <summary>The server core under actionlib's dialect, with a fake wire and a fake clock.</summary>
[TestKind(Kind.Unit)]
public sealed class ServerCoreRos1Tests
{
    private static readonly TimeSpan Coalescing = StatusArray<ActionStatus, GoalEvent>.Coalescing;

    public static IEnumerable<object[]> Pairs => ServerPairs.All(ActionServerDialect.Instance);

    [Theory]
    [MemberData(nameof(Pairs))]
    public Task Every_state_and_event_of_the_table_does_what_the_table_says_and_publishes_accordingly(ActionStatus state, GoalEvent trigger) =>
        ServerPairs.DriveAsync(ActionServerDialect.Instance, state, trigger);

    [Fact]
    public void Every_state_of_the_table_is_reachable_from_pending()
    {
        Assert.All(Harness.States(ActionServerDialect.Instance), s => Assert.NotNull(Harness.PathTo(ActionServerDialect.Instance, s)));
    }

    [Fact]
    public async Task A_dropped_connection_rejects_goals_never_taken_on_and_aborts_the_rest_firing_their_tokens_and_the_server_goes_on()
    {
        await using var server = new Harness(ActionServerDialect.Instance);
        ServerGoal<ActionStatus, GoalEvent> pending = await server.ArriveAsync("pending");
        ServerGoal<ActionStatus, GoalEvent> active = await server.ArriveAsync("active");
        await server.DecideAsync(active, GoalEvent.Accept);
        ServerGoal<ActionStatus, GoalEvent> done = await server.ArriveAsync("done");
        await server.DecideAsync(done, GoalEvent.Accept);
        await server.DecideAsync(done, GoalEvent.Succeed);
        server.Wire.Clear();

        server.Core.ConnectionLost("the connection to rosbridge was lost");
        await server.IdleAsync();

        Assert.Equal(ActionStatus.REJECTED, pending.State);
        Assert.Equal(ActionStatus.ABORTED, active.State);
        Assert.Equal(ActionStatus.SUCCEEDED, done.State);
        Assert.Equal("the connection to rosbridge was lost", active.Text);
        Assert.True(active.IsCancelRequested);
        await WhenFiredAsync(pending.Token);
        await WhenFiredAsync(active.Token);
        Assert.False(done.Token.IsCancellationRequested);
        Assert.Equal(new[] { ("pending", ActionStatus.REJECTED), ("active", ActionStatus.ABORTED) }, server.Wire.Results.Select(r => r.Goals[0]));
        Assert.Equal(0, server.Core.ActiveGoals);

        // Reconnected: the array goes out at once, listing the ends; new goals are taken as before.
        await server.SettleAsync();
        server.Wire.Clear();
        server.Core.Reconnected();
        await server.IdleAsync();
        Harness.Publication array = Assert.Single(server.Wire.Arrays);
        Assert.Equal(ActionStatus.ABORTED, array.StateOf("active"));
        ServerGoal<ActionStatus, GoalEvent> next = await server.ArriveAsync("after");
        Assert.True((await server.DecideAsync(next, GoalEvent.Accept)).Applied);
        Assert.Equal(1, server.Core.ActiveGoals);
    }

    [Fact]
    public async Task Stop_racing_a_handlers_result_ends_each_goal_once_with_one_result_and_later_decisions_are_refused()
    {
        for (int round = 0; round < 50; round++)
        {
            var server = new Harness(ActionServerDialect.Instance);
            ServerGoal<ActionStatus, GoalEvent> goal = await server.ArriveAsync("racing");
            await server.DecideAsync(goal, GoalEvent.Accept);

            Task<ServerCore<ActionStatus, GoalEvent>.Decision> result = Task.Run(() => server.Core.DecideAsync(goal, GoalEvent.Succeed, "", null));
            Task stop = Task.Run(() => server.Core.StopAsync("the action server stopped"));
            await Task.WhenAll(result, stop).WaitAsync(Harness.Timeout);
            await server.Core.Completion.WaitAsync(Harness.Timeout);

            Harness.Publication ended = Assert.Single(server.Wire.Results);
            Assert.Equal(goal.State, ended.StateOf("racing"));
            Assert.Equal((await result).Applied ? ActionStatus.SUCCEEDED : ActionStatus.ABORTED, goal.State);
            Assert.False((await server.Core.DecideAsync(goal, GoalEvent.Abort, "", null).WaitAsync(Harness.Timeout)).Applied);
            Assert.Single(server.Wire.Results);
        }
    }

    [Fact]
    public async Task Concurrent_hands_over_every_goal_at_once()
    {
        await using var server = new Harness(ActionServerDialect.Instance, ServerPolicy.Concurrent);
        foreach (string id in new[] { "a", "b", "c" })
        {
            await server.ArriveAsync(id);
        }

        Assert.Equal(new[] { "a", "b", "c" }, new[] { await server.NextHandedAsync(), await server.NextHandedAsync(), await server.NextHandedAsync() });
        Assert.Equal(3, server.Core.ActiveGoals);
    }

    [Fact]
    public async Task Simple_preempts_the_current_goal_replaces_the_waiting_one_recalls_an_older_one_and_hands_over_the_newest_next()
    {
        await using var server = new Harness(ActionServerDialect.Instance, ServerPolicy.Simple);
        ServerGoal<ActionStatus, GoalEvent> first = await server.ArriveAsync("first", stamp: 10);
        Assert.Equal("first", await server.NextHandedAsync());
        await server.DecideAsync(first, GoalEvent.Accept);

        ServerGoal<ActionStatus, GoalEvent> second = await server.ArriveAsync("second", stamp: 20);
        // The current goal's face hears the preemption on its queue, after its hand-over.
        Assert.Equal(("first", ActionStatus.PREEMPTING), await server.NextCancelAsync());
        await server.IdleAsync();
        Assert.Equal(ActionStatus.PREEMPTING, first.State);
        Assert.Equal(ActionStatus.PENDING, second.State);

        ServerGoal<ActionStatus, GoalEvent> third = await server.ArriveAsync("third", stamp: 30);
        Assert.Equal(ActionStatus.RECALLED, second.State);
        Assert.Equal("canceled: replaced by a newer goal", second.Text);
        ServerGoal<ActionStatus, GoalEvent> stale = await server.ArriveAsync("stale", stamp: 15);
        Assert.Equal(ActionStatus.RECALLED, stale.State);
        Assert.Equal("canceled: a goal stamped later was already received", stale.Text);

        Assert.False(server.AnyHanded);
        await server.DecideAsync(first, GoalEvent.Canceled);
        Assert.Equal("third", await server.NextHandedAsync());
        Assert.Equal(ActionStatus.PREEMPTED, first.State);
        Assert.Equal(ActionStatus.PENDING, third.State);
    }

    [Fact]
    public async Task A_cancel_by_id_before_its_goal_is_listed_recalling_and_recalls_the_goal_on_arrival()
    {
        await using var server = new Harness(ActionServerDialect.Instance);
        server.Core.Cancel("early", 0);
        await server.IdleAsync();
        Assert.Equal("early", server.Wire.Arrays.Last().Text);

        ServerGoal<ActionStatus, GoalEvent> goal = await server.ArriveAsync("early");

        Assert.Equal(ActionStatus.RECALLED, goal.State);
        Assert.Equal(("early", ActionStatus.RECALLED), Assert.Single(server.Wire.Results).Goals[0]);
        Assert.False(server.AnyHanded);
    }

    [Fact]
    public async Task A_cancel_by_stamp_cancels_goals_stamped_at_or_before_it_and_later_arrivals_so_stamped_and_one_with_neither_cancels_all()
    {
        await using var server = new Harness(ActionServerDialect.Instance);
        ServerGoal<ActionStatus, GoalEvent> old = await server.ArriveAsync("old", stamp: 100);
        ServerGoal<ActionStatus, GoalEvent> young = await server.ArriveAsync("young", stamp: 300);
        await server.DecideAsync(young, GoalEvent.Accept);

        server.Core.Cancel("", 200);
        // The face holding the goal hears of it on its queue, where the cancel is applied.
        Assert.Equal(("old", ActionStatus.RECALLING), await server.NextCancelAsync());
        await server.IdleAsync();
        Assert.Equal(ActionStatus.RECALLING, old.State);
        Assert.Equal(ActionStatus.ACTIVE, young.State);
        Assert.Equal(ActionStatus.RECALLED, (await server.ArriveAsync("late_but_old", stamp: 150)).State);

        server.Core.Cancel("", 0);
        Assert.Equal(("young", ActionStatus.PREEMPTING), await server.NextCancelAsync());
        await server.IdleAsync();
        Assert.Equal(ActionStatus.PREEMPTING, young.State);
        Assert.Equal(ActionStatus.RECALLING, old.State);
    }

    [Fact]
    public async Task Status_changes_go_out_at_most_once_per_50_ms_the_first_at_once_the_rest_folded_plus_the_periodic_array()
    {
        await using var server = new Harness(ActionServerDialect.Instance);
        server.Core.Start();
        await server.IdleAsync();
        Assert.Single(server.Wire.Arrays); // the periodic one, at start
        await server.SettleAsync();
        server.Clock.Advance(TimeSpan.FromMilliseconds(60));
        await server.IdleAsync();
        Assert.Equal(2, server.Wire.Arrays.Count()); // t = 200 ms: the periodic one
        server.Wire.Clear();

        // t = 210 ms: a burst of ten goals taken on within the interval.
        var goals = new List<ServerGoal<ActionStatus, GoalEvent>>();
        for (int i = 0; i < 10; i++)
        {
            ServerGoal<ActionStatus, GoalEvent> goal = await server.ArriveAsync($"burst_{i}");
            await server.DecideAsync(goal, GoalEvent.Accept);
            goals.Add(goal);
        }

        Harness.Publication first = Assert.Single(server.Wire.Arrays);
        // Read when published: the first change of the burst (burst_0 taken on), at once.
        Assert.Equal(new[] { ("burst_0", ActionStatus.ACTIVE) }, first.Goals.Where(g => g.Id.StartsWith("burst_", StringComparison.Ordinal)));

        server.Clock.Advance(Coalescing - TimeSpan.FromMilliseconds(1));
        await server.IdleAsync();
        Assert.Single(server.Wire.Arrays);
        server.Clock.Advance(TimeSpan.FromMilliseconds(1));
        await server.IdleAsync();
        Harness.Publication folded = server.Wire.Arrays.Last();
        Assert.Equal(2, server.Wire.Arrays.Count());
        Assert.All(goals, g => Assert.Equal(ActionStatus.ACTIVE, folded.StateOf(g.Id)));

        // Nothing changed since: the interval (t = 310 ms) ends quietly; the periodic array comes at 400 ms.
        server.Clock.Advance(Coalescing);
        await server.IdleAsync();
        Assert.Equal(2, server.Wire.Arrays.Count());
        server.Clock.Advance(TimeSpan.FromMilliseconds(89));
        await server.IdleAsync();
        Assert.Equal(2, server.Wire.Arrays.Count());
        server.Clock.Advance(TimeSpan.FromMilliseconds(1));
        await server.IdleAsync();
        Assert.Equal(3, server.Wire.Arrays.Count());
    }

    [Fact]
    public async Task No_array_shows_a_goal_older_than_its_result_and_ended_goals_are_listed_for_the_retention_then_dropped()
    {
        await using var server = new Harness(ActionServerDialect.Instance, retention: TimeSpan.FromSeconds(1));
        server.Core.Start();
        var goals = new List<ServerGoal<ActionStatus, GoalEvent>>();
        for (int i = 0; i < 20; i++)
        {
            ServerGoal<ActionStatus, GoalEvent> goal = await server.ArriveAsync($"g{i}");
            await server.DecideAsync(goal, GoalEvent.Accept);
            goals.Add(goal);
        }

        for (int i = 0; i < 20; i++)
        {
            await server.DecideAsync(goals[i], i % 2 == 0 ? GoalEvent.Succeed : GoalEvent.Abort);
            server.Clock.Advance(TimeSpan.FromMilliseconds(7));
            await server.IdleAsync();
        }

        await server.SettleAsync();
        var ended = new HashSet<string>();
        foreach (Harness.Publication p in server.Wire.Published)
        {
            if (p.Kind == "result")
            {
                ended.Add(p.Goals[0].Id);
            }
            else if (p.Kind == "status")
            {
                Assert.All(p.Goals.Where(g => ended.Contains(g.Id)), g => Assert.True(GoalTransitions.IsTerminal(g.State), $"{g.Id} listed {g.State} after its result"));
            }
        }

        Assert.Equal(20, ended.Count);
        Assert.True(server.Wire.Arrays.Last().Lists("g19"));
        server.Clock.Advance(TimeSpan.FromSeconds(1));
        await server.IdleAsync();
        Assert.DoesNotContain(server.Wire.Arrays.Last().Goals, g => g.Id.StartsWith("g", StringComparison.Ordinal));
    }

    [Fact]
    public async Task Feedback_carries_the_state_it_leaves_in_and_none_follows_the_result()
    {
        await using var server = new Harness(ActionServerDialect.Instance);
        ServerGoal<ActionStatus, GoalEvent> goal = await server.ArriveAsync("fed");
        Assert.True(server.Core.Feedback(goal, "while pending"));
        await server.DecideAsync(goal, GoalEvent.Accept);
        server.Core.Feedback(goal, "while active");
        await server.DecideAsync(goal, GoalEvent.CancelRequest);
        server.Core.Feedback(goal, "while preempting");
        await server.IdleAsync();

        // Posted just before the end: published before the result; posted after it: dropped, as is
        // the feedback of a goal not yet taken on.
        server.Core.Feedback(goal, "overtaken");
        Task<ServerCore<ActionStatus, GoalEvent>.Decision> end = server.Core.DecideAsync(goal, GoalEvent.Canceled, "", null);
        server.Core.Feedback(goal, "after the end");
        await end.WaitAsync(Harness.Timeout);
        await server.IdleAsync();

        Harness.Publication[] feedback = server.Wire.Published.Where(p => p.Kind == "feedback").ToArray();
        Assert.Equal(new object?[] { "while active", "while preempting", "overtaken" }, feedback.Select(f => f.Payload));
        Assert.Equal(new[] { ActionStatus.ACTIVE, ActionStatus.PREEMPTING, ActionStatus.PREEMPTING }, feedback.Select(f => f.StateOf("fed")));
        Harness.Publication[] all = server.Wire.Published.ToArray();
        int result = Array.FindIndex(all, p => p.Kind == "result");
        Assert.DoesNotContain(all.Skip(result), p => p.Kind == "feedback");
    }

    private static Task WhenFiredAsync(CancellationToken token)
    {
        var fired = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        token.Register(() => fired.TrySetResult());
        return fired.Task.WaitAsync(Harness.Timeout);
    }
}

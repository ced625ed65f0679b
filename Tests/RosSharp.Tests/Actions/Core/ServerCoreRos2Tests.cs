namespace RosSharp.Tests.Actions.Core;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using Xunit;
using Harness = ServerHarness<ros2::RosSharp.RosBridgeClient.Actionlib.ActionStatus, ros2::RosSharp.RosBridgeClient.Actions.Ros2.GoalEvent>;

/// <summary>The server core under the ROS 2 dialect (rosbridge's action operations), with a fake wire and a fake clock.</summary>
[TestKind(Kind.Unit)]
public sealed class ServerCoreRos2Tests
{
    // The ROS 2 event enum is internal: the theory takes its number.
    public static IEnumerable<object[]> Pairs =>
        ServerPairs.All(ActionServerDialect.Instance).Select(pair => new[] { pair[0], (int)(GoalEvent)pair[1] });

    [Theory]
    [MemberData(nameof(Pairs))]
    public Task Every_state_and_event_of_the_table_does_what_the_table_says_and_publishes_accordingly(ActionStatus state, int trigger) =>
        ServerPairs.DriveAsync(ActionServerDialect.Instance, state, (GoalEvent)trigger);

    [Fact]
    public void Every_state_of_the_table_is_reachable_from_unknown()
    {
        Assert.All(Harness.States(ActionServerDialect.Instance), s => Assert.NotNull(Harness.PathTo(ActionServerDialect.Instance, s)));
    }

    [Fact]
    public async Task A_dropped_connection_refuses_unknown_goals_cancels_accepted_ones_and_aborts_the_rest_and_new_goals_are_taken_after()
    {
        await using var server = new Harness(ActionServerDialect.Instance);
        ServerGoal<ActionStatus, GoalEvent> unknown = await server.ArriveAsync("unknown");
        ServerGoal<ActionStatus, GoalEvent> accepted = await server.ArriveAsync("accepted");
        await server.DecideAsync(accepted, GoalEvent.Accept);
        ServerGoal<ActionStatus, GoalEvent> executing = await server.ArriveAsync("executing");
        await server.DecideAsync(executing, GoalEvent.Accept);
        await server.DecideAsync(executing, GoalEvent.Execute);
        server.Wire.Clear();

        server.Core.ConnectionLost("the connection to rosbridge was lost");
        await server.IdleAsync();

        Assert.Equal(
            new[] { ("unknown", ActionStatus.STATUS_ABORTED), ("accepted", ActionStatus.STATUS_CANCELED), ("executing", ActionStatus.STATUS_ABORTED) },
            server.Wire.Results.Select(r => r.Goals[0]));
        Assert.Empty(server.Wire.Arrays);
        Assert.All(new[] { unknown, accepted, executing }, g => Assert.True(g.IsCancelRequested));
        Assert.Equal(0, server.Core.ActiveGoals);

        // Ended goals are forgotten at once (no status array lists them): the same id is a new goal.
        ServerGoal<ActionStatus, GoalEvent> again = await server.ArriveAsync("executing");
        Assert.True((await server.DecideAsync(again, GoalEvent.Accept)).Applied);
        Assert.Equal(1, server.Core.ActiveGoals);
    }

    [Fact]
    public async Task A_cancel_before_the_accept_is_kept_and_applied_once_the_goal_executes()
    {
        await using var server = new Harness(ActionServerDialect.Instance);
        ServerGoal<ActionStatus, GoalEvent> goal = await server.ArriveAsync("early_cancel");
        Assert.Equal("early_cancel", await server.NextHandedAsync());

        server.Core.Cancel("early_cancel", 0);
        await server.IdleAsync();
        await server.Core.DecideAsync(goal, s => new ServerCore<ActionStatus, GoalEvent>.Step(new[] { GoalEvent.Accept, GoalEvent.Execute }, null), null).WaitAsync(Harness.Timeout);

        // The face's own queue: the cancel was asked there (refused: no edge yet), then applied after the execute.
        Assert.Equal(("early_cancel", ActionStatus.STATUS_CANCELING), await server.NextCancelAsync());
        await server.IdleAsync();
        Assert.Equal(ActionStatus.STATUS_CANCELING, goal.State);
        Assert.True(goal.IsCancelRequested);
    }

    [Fact]
    public async Task Queued_hands_over_one_goal_at_a_time_in_order_and_a_goal_canceled_while_waiting_ends_canceled_unseen()
    {
        await using var server = new Harness(ActionServerDialect.Instance, ServerPolicy.Queued);
        ServerGoal<ActionStatus, GoalEvent> first = await server.ArriveAsync("first");
        ServerGoal<ActionStatus, GoalEvent> second = await server.ArriveAsync("second");
        ServerGoal<ActionStatus, GoalEvent> third = await server.ArriveAsync("third");
        Assert.Equal("first", await server.NextHandedAsync());

        server.Core.Cancel("second", 0);
        await server.IdleAsync();
        Assert.Equal(ActionStatus.STATUS_CANCELED, second.State);
        Assert.Equal(("second", ActionStatus.STATUS_CANCELED), Assert.Single(server.Wire.Results).Goals[0]);
        Assert.False(server.AnyHanded);

        await server.DecideAsync(first, GoalEvent.Accept);
        await server.DecideAsync(first, GoalEvent.Execute);
        Assert.False(server.AnyHanded);
        await server.DecideAsync(first, GoalEvent.Succeed);
        Assert.Equal("third", await server.NextHandedAsync());
        Assert.Equal(ActionStatus.STATUS_UNKNOWN, third.State);
    }

    [Fact]
    public async Task Stop_ends_every_goal_once_publishes_no_status_and_refuses_what_comes_after()
    {
        var server = new Harness(ActionServerDialect.Instance, ServerPolicy.Queued);
        ServerGoal<ActionStatus, GoalEvent> running = await server.ArriveAsync("running");
        await server.DecideAsync(running, GoalEvent.Accept);
        await server.DecideAsync(running, GoalEvent.Execute);
        ServerGoal<ActionStatus, GoalEvent> waiting = await server.ArriveAsync("waiting");

        Task<ServerCore<ActionStatus, GoalEvent>.Decision> result = Task.Run(() => server.Core.DecideAsync(running, GoalEvent.Succeed, null, null));
        await server.Core.StopAsync("the action server stopped").WaitAsync(Harness.Timeout);
        await result.WaitAsync(Harness.Timeout);

        Assert.Equal(ActionStatus.STATUS_ABORTED, waiting.State);
        Assert.Equal((await result).Applied ? ActionStatus.STATUS_SUCCEEDED : ActionStatus.STATUS_ABORTED, running.State);
        Assert.Equal(2, server.Wire.Results.Count());
        Assert.Empty(server.Wire.Arrays);
        server.Core.Arrive(server.NewGoal("late"), () => { });
        Assert.False((await server.Core.DecideAsync(running, GoalEvent.Abort, null, null).WaitAsync(Harness.Timeout)).Applied);
        Assert.Equal(2, server.Wire.Results.Count());
    }
}

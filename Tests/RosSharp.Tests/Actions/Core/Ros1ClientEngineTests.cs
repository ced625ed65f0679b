namespace RosSharp.Tests.Actions.Core;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using Xunit;
using Harness = ClientEngineHarness<RosSharp.RosBridgeClient.Actionlib.ActionStatus>;

/// <summary>
/// The client engine under actionlib's dialect, on a fake wire and a fake clock: every state a
/// goal can be in on the client, against every status a report, a feedback or a result can carry,
/// the watchdog, a drop and its reconnect, and disposal. The states and statuses come from the
/// dialect and the enum, so a new one is covered without a new test.
/// </summary>
[TestKind(Kind.Unit)]
public sealed class Ros1ClientEngineTests
{
    private static readonly ClientDialect<ActionStatus> Dialect =
        ActionClientDialect.For(ActionlibTopics.For<GoalID>("/fibonacci", "actionlib_tutorials/FibonacciAction"));

    private static readonly TimeSpan ServerTimeout = TimeSpan.FromSeconds(1);

    /// <summary>Every status on the wire (the enum but NO_GOAL, which never travels).</summary>
    private static IEnumerable<ActionStatus> Reported =>
        Enum.GetValues(typeof(ActionStatus)).Cast<ActionStatus>().Where(s => s != ActionStatus.NO_GOAL);

    /// <summary>Every state a live goal can be in on the client: the initial one and each live status the server can move it to.</summary>
    private static IEnumerable<ActionStatus> LiveStates =>
        Reported.Where(s => !Dialect.IsTerminal(s) && (s == Dialect.Initial || Dialect.CanReach(Dialect.Initial, s)));

    public static IEnumerable<object[]> StatesAndReports() =>
        from ActionStatus state in LiveStates from ActionStatus report in Reported select new object[] { state, report };

    public static IEnumerable<object[]> States() => LiveStates.Select(s => new object[] { s });

    [Fact]
    public void The_live_states_are_actionlibs_four()
    {
        Assert.Equal(
            new HashSet<ActionStatus> { ActionStatus.PENDING, ActionStatus.ACTIVE, ActionStatus.PREEMPTING, ActionStatus.RECALLING },
            new HashSet<ActionStatus>(LiveStates));
    }

    [Theory]
    [MemberData(nameof(StatesAndReports))]
    public async Task A_status_array_entry_moves_a_goal_on_only_to_a_newer_live_status(ActionStatus state, ActionStatus report)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        h.Report(1, (goal, report));
        await h.IdleAsync(goal);

        Assert.Equal(Newer(state, report) ? report : state, goal.State);
        Assert.False(goal.Ended, "a status array never ends a goal: the result does");
    }

    [Theory]
    [MemberData(nameof(StatesAndReports))]
    public async Task A_feedback_is_delivered_and_its_status_taken_only_if_newer(ActionStatus state, ActionStatus report)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        h.Engine.PostFeedback(goal.Id, report, "", "feedback 1");
        await h.IdleAsync(goal);

        Assert.Equal(new[] { "feedback 1" }, goal.Feedback);
        Assert.Equal(Newer(state, report) ? report : state, goal.State);
        Assert.False(goal.Ended);
    }

    [Theory]
    [MemberData(nameof(StatesAndReports))]
    public async Task A_result_ends_the_goal_once_with_its_status_or_LOST_if_it_names_no_end(ActionStatus state, ActionStatus report)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        h.Engine.PostResult(goal.Id, report, "why", "result 1");
        h.Engine.PostResult(goal.Id, ActionStatus.SUCCEEDED, "", "result 2");
        await h.IdleAsync(goal);

        Assert.Equal(1, goal.Ends);
        Assert.Equal("result 1", goal.ResultMessage);
        if (report is ActionStatus.SUCCEEDED or ActionStatus.ABORTED or ActionStatus.PREEMPTED or ActionStatus.RECALLED or ActionStatus.REJECTED)
        {
            Assert.Equal(report, goal.State);
            Assert.Equal("why", goal.EndText);
        }
        else
        {
            Assert.Equal(ActionStatus.LOST, goal.State);
            Assert.Equal($"the server ended the goal with the status {report}: why", goal.EndText);
        }

        Assert.Equal(0, h.Engine.ActiveGoals);
    }

    [Theory]
    [MemberData(nameof(States))]
    public async Task A_server_silent_for_five_server_timeouts_ends_the_goal_LOST_on_the_fake_clock(ActionStatus state)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        await h.AdvanceAsync(TimeSpan.FromTicks(5 * ServerTimeout.Ticks) - TimeSpan.FromMilliseconds(100), goal);
        Assert.False(goal.Ended, "still within the silence the watchdog allows");

        await h.AdvanceAsync(TimeSpan.FromMilliseconds(300), goal);
        Assert.Equal(ActionStatus.LOST, goal.State);
        Assert.Equal("the action server on /fibonacci stopped publishing its status for 5 s", goal.EndText);
    }

    [Theory]
    [MemberData(nameof(States))]
    public async Task A_status_array_each_second_keeps_the_watchdog_quiet(ActionStatus state)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        for (int second = 0; second < 20; second++)
        {
            await h.AdvanceAsync(TimeSpan.FromMilliseconds(900), goal);
            h.Report(1, (goal, state));
        }

        await h.IdleAsync(goal);
        Assert.False(goal.Ended);
        Assert.Equal(state, goal.State);
    }

    [Theory]
    [MemberData(nameof(States))]
    public async Task A_drop_ends_the_goal_LOST_and_reports_from_the_broken_connection_are_ignored(ActionStatus state)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        h.Engine.PostConnectionLost("the connection broke", 1);
        h.Report(1, (goal, ActionStatus.ACTIVE));
        h.Engine.PostResult(goal.Id, ActionStatus.SUCCEEDED, "", "late");
        await h.IdleAsync(goal);

        Assert.Equal(1, goal.Ends);
        Assert.Equal(ActionStatus.LOST, goal.State);
        Assert.Equal("the connection broke", goal.EndText);
        Assert.False(h.Engine.IsServerHeard, "a status heard on the broken connection says nothing of the next");
    }

    [Fact]
    public async Task After_a_reconnect_a_goal_waits_for_the_server_on_the_new_connection()
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal first = await GoalInAsync(h, ActionStatus.ACTIVE);
        h.Engine.PostConnectionLost("the connection broke", 1);
        h.Report(1); // waited in the queue past the break
        h.Wire.ConnectionNumber = 2;
        h.Engine.PostConnected();
        await h.IdleAsync(first);

        Harness.FakeGoal second = await h.SendAsync();
        Assert.DoesNotContain(second.Id, h.Wire.Sent);

        h.Report(2);
        await h.IdleAsync(second);
        Assert.Contains(second.Id, h.Wire.Sent);
        Assert.False(second.Ended);
    }

    [Fact]
    public async Task A_goal_sent_while_the_socket_reconnects_ends_LOST_and_is_never_sent()
    {
        await using var h = new Harness(Dialect);
        h.Report(1);
        Harness.FakeGoal goal = await h.SendAsync(reconnecting: true);

        Assert.Equal(ActionStatus.LOST, goal.State);
        Assert.Equal("the connection to rosbridge was lost and the socket is reconnecting; the goal was not sent", goal.EndText);
        Assert.Empty(h.Wire.Sent);
        Assert.Equal(0, h.Engine.ActiveGoals);
    }

    [Fact]
    public async Task An_unsent_goal_ends_LOST_one_server_timeout_after_the_connection_opened_not_before()
    {
        await using var h = new Harness(Dialect, connected: false);
        Harness.FakeGoal goal = await h.SendAsync();
        await h.AdvanceAsync(TimeSpan.FromSeconds(10), goal);
        Assert.False(goal.Ended, "the wait for the server starts once the connection is open");

        h.Wire.IsConnected = true;
        h.Engine.PostConnected();
        await h.IdleAsync(goal); // the engine stamps the opening when it handles it
        await h.AdvanceAsync(ServerTimeout - TimeSpan.FromMilliseconds(100), goal);
        Assert.False(goal.Ended);

        await h.AdvanceAsync(TimeSpan.FromMilliseconds(300), goal);
        Assert.Equal(ActionStatus.LOST, goal.State);
        Assert.Equal("no action server is publishing on /fibonacci/status", goal.EndText);
        Assert.Empty(h.Wire.Sent);
    }

    [Fact]
    public async Task An_unsent_goal_goes_out_with_the_first_status_array()
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await h.SendAsync();
        Assert.Empty(h.Wire.Sent);

        h.Report(1);
        await h.IdleAsync(goal);
        Assert.Equal(new[] { goal.Id }, h.Wire.Sent);
    }

    [Fact]
    public async Task A_goal_the_server_stops_listing_ends_LOST_after_a_server_timeout_of_grace()
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, ActionStatus.ACTIVE);

        await h.AdvanceAsync(TimeSpan.FromMilliseconds(100));
        h.Report(1);
        await h.AdvanceAsync(ServerTimeout - TimeSpan.FromMilliseconds(100));
        h.Report(1);
        await h.IdleAsync(goal);
        Assert.False(goal.Ended, "within the grace a result may still come");

        await h.AdvanceAsync(TimeSpan.FromMilliseconds(200));
        h.Report(1);
        await h.IdleAsync(goal);
        Assert.Equal(ActionStatus.LOST, goal.State);
        Assert.Equal($"the action server on /fibonacci no longer lists goal {goal.Id}", goal.EndText);
    }

    [Fact]
    public async Task Canceling_an_unsent_goal_recalls_it_here_and_tells_no_server()
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await h.SendAsync();

        await h.Engine.CancelAsync(new CancelRequest(goal.Id, null));
        await h.IdleAsync(goal);

        Assert.Equal(ActionStatus.RECALLED, goal.State);
        Assert.Equal("canceled before it was sent to a server", goal.EndText);
        Assert.Empty(h.Wire.Cancels);
        Assert.Empty(h.Wire.Sent);
    }

    [Theory]
    [MemberData(nameof(States))]
    public async Task Canceling_a_sent_goal_asks_the_server_and_leaves_the_state_to_it(ActionStatus state)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        await h.Engine.CancelAsync(new CancelRequest(goal.Id, null));
        await h.IdleAsync(goal);

        Assert.Equal(new[] { new CancelRequest(goal.Id, null) }, h.Wire.Cancels);
        Assert.Equal(state, goal.State);
        Assert.False(goal.Ended);
    }

    [Fact]
    public async Task Canceling_all_recalls_the_unsent_goals_and_still_tells_the_server()
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal unsent = await h.SendAsync();

        await h.Engine.CancelAsync(CancelRequest.All);
        await h.IdleAsync(unsent);

        Assert.Equal(ActionStatus.RECALLED, unsent.State);
        Assert.Equal(new[] { CancelRequest.All }, h.Wire.Cancels);
    }

    [Fact]
    public async Task A_goal_the_wire_refuses_or_loses_before_it_left_ends_LOST_with_why()
    {
        await using var h = new Harness(Dialect);
        h.Report(1);
        h.Wire.Refusal = "the socket is closed";
        Harness.FakeGoal refused = await h.SendAsync();
        h.Wire.Refusal = null;
        Harness.FakeGoal caught = await h.SendAsync();
        h.Engine.PostSendFailed(caught.Entry, "the connection to rosbridge was lost before the goal was sent");
        await h.IdleAsync(refused, caught);

        Assert.Equal((ActionStatus.LOST, "the socket is closed"), (refused.State, refused.EndText));
        Assert.Equal((ActionStatus.LOST, "the connection to rosbridge was lost before the goal was sent"), (caught.State, caught.EndText));
        Assert.True(caught.Entry.Ended, "the wire's writer reads this to drop it");
    }

    [Theory]
    [MemberData(nameof(States))]
    public async Task Disposal_ends_the_goal_LOST_stops_the_wire_and_ignores_what_comes_after(ActionStatus state)
    {
        var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        await h.DisposeAsync();
        h.Engine.PostResult(goal.Id, ActionStatus.SUCCEEDED, "", "late");
        h.Engine.PostFeedback(goal.Id, ActionStatus.ACTIVE, "", "late");
        await h.IdleAsync(goal);

        Assert.Equal(1, goal.Ends);
        Assert.Equal((ActionStatus.LOST, "the action client was disposed"), (goal.State, goal.EndText));
        Assert.Empty(goal.Feedback);
        Assert.True(h.Wire.Stopped);
        Harness.FakeGoal after = await h.SendAsync();
        Assert.Equal((ActionStatus.LOST, "the action client was disposed"), (after.State, after.EndText));
    }

    [Theory]
    [InlineData(true)]
    [InlineData(false)]
    public async Task Disposal_racing_a_result_gives_one_end_the_first_posted(bool resultFirst)
    {
        var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, ActionStatus.ACTIVE);

        await h.RaceDisposalWithResultAsync(goal, ActionStatus.SUCCEEDED, resultFirst);

        Assert.Equal(1, goal.Ends);
        Assert.Equal(resultFirst ? ActionStatus.SUCCEEDED : ActionStatus.LOST, goal.State);
    }

    [Fact]
    public async Task A_status_array_of_twenty_thousand_other_goals_still_finds_ours()
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, ActionStatus.PENDING);
        var entries = Enumerable.Range(0, 20_000).Select(i => new StatusEntry<ActionStatus>($"other-{i}", ActionStatus.ACTIVE, "")).ToList();
        entries.Add(new StatusEntry<ActionStatus>(goal.Id, ActionStatus.ACTIVE, "running"));

        h.Engine.PostStatus(entries, 1);
        await h.IdleAsync(goal);

        Assert.Equal(ActionStatus.ACTIVE, goal.State);
    }

    // Written from actionlib's ServerGoalHandle, independently of the table: the newer-status rule for a few pairs.
    [Theory]
    [InlineData(ActionStatus.ACTIVE, ActionStatus.PENDING, false)]
    [InlineData(ActionStatus.PREEMPTING, ActionStatus.ACTIVE, false)]
    [InlineData(ActionStatus.PENDING, ActionStatus.PREEMPTING, true)]
    [InlineData(ActionStatus.RECALLING, ActionStatus.PREEMPTING, true)]
    [InlineData(ActionStatus.ACTIVE, ActionStatus.RECALLING, false)]
    public async Task Known_pairs_follow_actionlib(ActionStatus state, ActionStatus report, bool taken)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);
        h.Report(1, (goal, report));
        await h.IdleAsync(goal);
        Assert.Equal(taken ? report : state, goal.State);
    }

    private static bool Newer(ActionStatus state, ActionStatus report) =>
        !Dialect.IsTerminal(report) && report != state && Dialect.CanReach(state, report);

    [Fact]
    public async Task Disposal_and_a_result_posted_on_two_threads_at_once_give_one_consistent_end()
    {
        for (int round = 0; round < 100; round++)
        {
            var h = new Harness(Dialect);
            Harness.FakeGoal goal = await GoalInAsync(h, ActionStatus.ACTIVE);

            await h.RaceDisposalWithResultOnTwoThreadsAsync(goal, ActionStatus.SUCCEEDED);

            Assert.Equal(1, goal.Ends);
            Assert.Contains(goal.State, new[] { ActionStatus.SUCCEEDED, ActionStatus.LOST });
            Assert.Equal(goal.State == ActionStatus.SUCCEEDED ? "result" : null, goal.ResultMessage);
        }
    }

    /// <summary>A goal sent to a server that was heard, then moved to <paramref name="state"/> by a status array.</summary>
    private static async Task<Harness.FakeGoal> GoalInAsync(Harness h, ActionStatus state)
    {
        h.Report(1);
        Harness.FakeGoal goal = await h.SendAsync();
        Assert.Contains(goal.Id, h.Wire.Sent);
        if (state != Dialect.Initial)
        {
            h.Report(1, (goal, state));
            await h.IdleAsync(goal);
        }

        Assert.Equal(state, goal.State);
        return goal;
    }
}

namespace RosSharp.Tests.Actions.Core;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using Xunit;
using Dialects = ros2::RosSharp.RosBridgeClient.Actions.Ros2.ActionClientDialect;
using Harness = ClientEngineHarness<ros2::RosSharp.RosBridgeClient.Actionlib.ActionStatus>;

/// <summary>
/// The client engine under the ROS 2 dialect (rosbridge's action operations), on a fake wire and
/// a fake clock: every state a goal can be in on the client — as sent, executing after a
/// feedback, canceling after a cancel — against a feedback, each result, a cancel, a drop and
/// disposal. The states come from the dialect, so a new one is covered without a new test.
/// </summary>
[TestKind(Kind.Unit)]
public sealed class Ros2ClientEngineTests
{
    private static readonly ClientDialect<ActionStatus> Dialect = Dialects.Instance;

    /// <summary>Every state the client itself can put a live goal in.</summary>
    private static IEnumerable<ActionStatus> LiveStates =>
        new[] { Dialect.Initial, Dialect.FeedbackImplies, Dialect.CancelRequested }.OfType<ActionStatus>().Distinct();

    private static IEnumerable<ActionStatus> Terminals =>
        Enum.GetValues(typeof(ActionStatus)).Cast<ActionStatus>().Where(Dialect.IsTerminal);

    public static IEnumerable<object[]> States() => LiveStates.Select(s => new object[] { s });

    public static IEnumerable<object[]> StatesAndEnds() =>
        from ActionStatus state in LiveStates from ActionStatus end in Terminals select new object[] { state, end };

    [Fact]
    public void The_live_states_are_unknown_executing_and_canceling()
    {
        Assert.Equal(
            new HashSet<ActionStatus> { ActionStatus.STATUS_UNKNOWN, ActionStatus.STATUS_EXECUTING, ActionStatus.STATUS_CANCELING },
            new HashSet<ActionStatus>(LiveStates));
    }

    [Fact]
    public async Task A_goal_goes_out_at_once_with_no_server_to_wait_for()
    {
        await using var h = new Harness(Dialect, connected: false);
        Harness.FakeGoal goal = await h.SendAsync();

        Assert.Equal(new[] { goal.Id }, h.Wire.Sent);
        await h.AdvanceAsync(TimeSpan.FromMinutes(1), goal);
        Assert.False(goal.Ended, "no watchdog: the socket reports a drop as the goal's result");
    }

    [Theory]
    [MemberData(nameof(States))]
    public async Task A_feedback_is_delivered_and_means_executing_unless_canceling(ActionStatus state)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        h.Engine.PostFeedback(goal.Id, null, "", "feedback 2");
        await h.IdleAsync(goal);

        Assert.Equal("feedback 2", goal.Feedback.Last());
        Assert.Equal(state == ActionStatus.STATUS_CANCELING ? ActionStatus.STATUS_CANCELING : ActionStatus.STATUS_EXECUTING, goal.State);
        Assert.False(goal.Ended);
    }

    [Theory]
    [MemberData(nameof(StatesAndEnds))]
    public async Task A_result_ends_the_goal_once_with_its_status(ActionStatus state, ActionStatus end)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        h.Engine.PostResult(goal.Id, end, "why", "result 1");
        h.Engine.PostResult(goal.Id, ActionStatus.STATUS_SUCCEEDED, "", "result 2");
        h.Engine.PostFeedback(goal.Id, null, "", "late");
        await h.IdleAsync(goal);

        Assert.Equal(1, goal.Ends);
        Assert.Equal((end, "why", "result 1"), (goal.State, goal.EndText, goal.ResultMessage));
        Assert.DoesNotContain("late", goal.Feedback);
        Assert.Equal(0, h.Engine.ActiveGoals);
    }

    [Theory]
    [MemberData(nameof(States))]
    public async Task A_cancel_is_sent_and_means_canceling(ActionStatus state)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);
        int before = h.Wire.Cancels.Count;

        await h.Engine.CancelAsync(new CancelRequest(goal.Id, null));
        await h.IdleAsync(goal);

        Assert.Equal(before + 1, h.Wire.Cancels.Count);
        Assert.Equal(ActionStatus.STATUS_CANCELING, goal.State);
        Assert.False(goal.Ended);
    }

    [Theory]
    [MemberData(nameof(Ends))]
    public async Task A_cancel_of_an_ended_goal_sends_nothing(ActionStatus end)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await h.SendAsync();
        h.Engine.PostResult(goal.Id, end, "", null!);

        await h.Engine.CancelAsync(new CancelRequest(goal.Id, null));
        await h.IdleAsync(goal);

        Assert.Empty(h.Wire.Cancels);
        Assert.Equal(end, goal.State);
    }

    public static IEnumerable<object[]> Ends() => Terminals.Select(s => new object[] { s });

    [Theory]
    [MemberData(nameof(States))]
    public async Task A_drop_the_socket_reports_as_an_aborted_result_ends_the_goal_aborted_with_the_reason(ActionStatus state)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        h.Engine.PostResult(goal.Id, Dialect.Lost, "the connection to rosbridge was lost", null!);
        await h.IdleAsync(goal);

        Assert.Equal((ActionStatus.STATUS_ABORTED, "the connection to rosbridge was lost"), (goal.State, goal.EndText));
        Assert.Null(goal.ResultMessage);
    }

    [Theory]
    [MemberData(nameof(States))]
    public async Task A_drop_told_to_the_engine_ends_the_goal_aborted(ActionStatus state)
    {
        await using var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        h.Engine.PostConnectionLost("the connection broke", 1);
        h.Engine.PostResult(goal.Id, ActionStatus.STATUS_SUCCEEDED, "", "late");
        await h.IdleAsync(goal);

        Assert.Equal(1, goal.Ends);
        Assert.Equal((ActionStatus.STATUS_ABORTED, "the connection broke"), (goal.State, goal.EndText));
    }

    [Theory]
    [MemberData(nameof(States))]
    public async Task Disposal_ends_the_goal_aborted_and_ignores_the_late_result(ActionStatus state)
    {
        var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, state);

        await h.DisposeAsync();
        h.Engine.PostResult(goal.Id, ActionStatus.STATUS_SUCCEEDED, "", "late");
        await h.IdleAsync(goal);

        Assert.Equal(1, goal.Ends);
        Assert.Equal((ActionStatus.STATUS_ABORTED, "the action client was disposed"), (goal.State, goal.EndText));
        Assert.Null(goal.ResultMessage);
    }

    [Theory]
    [InlineData(true)]
    [InlineData(false)]
    public async Task Disposal_racing_a_result_gives_one_end_the_first_posted(bool resultFirst)
    {
        var h = new Harness(Dialect);
        Harness.FakeGoal goal = await GoalInAsync(h, ActionStatus.STATUS_EXECUTING);

        await h.RaceDisposalWithResultAsync(goal, ActionStatus.STATUS_SUCCEEDED, resultFirst);

        Assert.Equal(1, goal.Ends);
        Assert.Equal(resultFirst ? ActionStatus.STATUS_SUCCEEDED : ActionStatus.STATUS_ABORTED, goal.State);
    }

    [Fact]
    public async Task Disposal_and_a_result_posted_on_two_threads_at_once_give_one_consistent_end()
    {
        for (int round = 0; round < 100; round++)
        {
            var h = new Harness(Dialect);
            Harness.FakeGoal goal = await GoalInAsync(h, ActionStatus.STATUS_EXECUTING);

            await h.RaceDisposalWithResultOnTwoThreadsAsync(goal, ActionStatus.STATUS_SUCCEEDED);

            Assert.Equal(1, goal.Ends);
            Assert.Contains(goal.State, new[] { ActionStatus.STATUS_SUCCEEDED, ActionStatus.STATUS_ABORTED });
            Assert.Equal(goal.State == ActionStatus.STATUS_SUCCEEDED ? "result" : null, goal.ResultMessage);
        }
    }

    /// <summary>A goal sent, then put in <paramref name="state"/> by what the client can do: a feedback, or a cancel.</summary>
    private static async Task<Harness.FakeGoal> GoalInAsync(Harness h, ActionStatus state)
    {
        Harness.FakeGoal goal = await h.SendAsync();
        if (state == Dialect.FeedbackImplies)
        {
            h.Engine.PostFeedback(goal.Id, null, "", "feedback 1");
        }
        else if (state == Dialect.CancelRequested)
        {
            await h.Engine.CancelAsync(new CancelRequest(goal.Id, null));
        }

        await h.IdleAsync(goal);
        Assert.Equal(state, goal.State);
        return goal;
    }
}

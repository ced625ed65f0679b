namespace RosSharp.Tests.Actions.Neutral;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Linq;
using RosSharp.RosBridgeClient.Actions;
using Xunit;
using A1 = RosSharp.RosBridgeClient.Actions.Ros1;
using A2 = ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using Ros1Fib = RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using Ros1Status = RosSharp.RosBridgeClient.Actionlib.ActionStatus;
using Ros2Fib = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using Ros2Status = ros2::RosSharp.RosBridgeClient.Actionlib.ActionStatus;

/// <summary>Each dialect's statuses in the words both share: every status has its neutral word, and every terminal one its outcome.</summary>
[TestKind(Kind.Unit)]
public class NeutralStatusTests
{
    private static readonly Dictionary<Ros1Status, GoalState> Ros1 = new()
    {
        [Ros1Status.NO_GOAL] = GoalState.Pending,
        [Ros1Status.PENDING] = GoalState.Pending,
        [Ros1Status.ACTIVE] = GoalState.Active,
        [Ros1Status.PREEMPTING] = GoalState.Canceling,
        [Ros1Status.RECALLING] = GoalState.Canceling,
        [Ros1Status.SUCCEEDED] = GoalState.Succeeded,
        [Ros1Status.PREEMPTED] = GoalState.Canceled,
        [Ros1Status.RECALLED] = GoalState.Canceled,
        [Ros1Status.ABORTED] = GoalState.Aborted,
        [Ros1Status.REJECTED] = GoalState.Rejected,
        [Ros1Status.LOST] = GoalState.Lost,
    };

    private static readonly Dictionary<Ros2Status, GoalState> Ros2 = new()
    {
        [Ros2Status.STATUS_NO_GOAL] = GoalState.Pending,
        [Ros2Status.STATUS_UNKNOWN] = GoalState.Pending,
        [Ros2Status.STATUS_ACCEPTED] = GoalState.Pending,
        [Ros2Status.STATUS_EXECUTING] = GoalState.Active,
        [Ros2Status.STATUS_CANCELING] = GoalState.Canceling,
        [Ros2Status.STATUS_SUCCEEDED] = GoalState.Succeeded,
        [Ros2Status.STATUS_CANCELED] = GoalState.Canceled,
        [Ros2Status.STATUS_ABORTED] = GoalState.Aborted,
    };

    [Fact]
    public void Every_status_of_both_dialects_is_named_here()
    {
        Assert.Equal(Enum.GetValues<Ros1Status>().OrderBy(s => s), Ros1.Keys.OrderBy(s => s));
        Assert.Equal(Enum.GetValues<Ros2Status>().OrderBy(s => s), Ros2.Keys.OrderBy(s => s));
    }

    [Fact]
    public void A_ROS_1_status_reads_in_the_shared_words_on_its_state_machine()
    {
        foreach ((Ros1Status status, GoalState state) in Ros1)
        {
            Assert.Equal(state, A1.NeutralStatus.State(status));
        }
    }

    [Fact]
    public void A_ROS_2_status_reads_in_the_shared_words_on_its_state_machine()
    {
        foreach ((Ros2Status status, GoalState state) in Ros2)
        {
            Assert.Equal(state, A2.NeutralStatus.State(status));
        }
    }

    [Fact]
    public void A_ROS_1_result_names_its_end_in_the_shared_words_and_keeps_its_own_status()
    {
        foreach ((Ros1Status status, GoalState state) in Ros1.Where(p => p.Value >= GoalState.Succeeded))
        {
            IGoalResult<Ros1Fib.FibonacciResult> result = new A1.GoalResult<Ros1Fib.FibonacciResult>(status, null, "why");
            Assert.Equal((GoalOutcome)state, result.Outcome);
            Assert.Equal<object>(status, result.DialectStatus);
            Assert.Equal(state == GoalState.Succeeded, result.Succeeded);
            Assert.Equal(state == GoalState.Succeeded ? null : "why", result.Error);
        }
    }

    [Fact]
    public void A_ROS_2_result_names_its_end_in_the_shared_words_and_keeps_its_own_status()
    {
        foreach ((Ros2Status status, GoalState state) in Ros2.Where(p => p.Value >= GoalState.Succeeded))
        {
            IGoalResult<Ros2Fib.FibonacciResult> result = new A2.GoalResult<Ros2Fib.FibonacciResult>(status, null, "why");
            Assert.Equal((GoalOutcome)state, result.Outcome);
            Assert.Equal<object>(status, result.DialectStatus);
            Assert.Equal(state == GoalState.Succeeded, result.Succeeded);
            Assert.Null(result.StatusText);
        }
    }

    [Fact]
    public void Every_outcome_is_the_terminal_state_of_the_same_name()
    {
        foreach (GoalOutcome outcome in Enum.GetValues<GoalOutcome>())
        {
            Assert.Equal(outcome.ToString(), ((GoalState)outcome).ToString());
        }

        Assert.Equal(
            Enum.GetValues<GoalState>().Where(s => s >= GoalState.Succeeded).Select(s => s.ToString()),
            Enum.GetValues<GoalOutcome>().Select(o => o.ToString()));
    }
}

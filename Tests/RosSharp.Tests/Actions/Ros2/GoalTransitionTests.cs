namespace RosSharp.Tests.Actions.Ros2;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Linq;
using RosSharp.RosBridgeClient.Actions.Core;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using Xunit;
using ros2::RosSharp.RosBridgeClient.Actionlib;

[TestKind(Kind.Unit)]
public class GoalTransitionTests
{
    // Written from action_msgs/GoalStatus and rcl_action, independently of the library's table:
    // event → (from, to). Reject is the decision before acceptance, reported as aborted.
    private static readonly (ActionStatus From, GoalEvent Event, ActionStatus To)[] Legal =
    {
        (ActionStatus.STATUS_UNKNOWN, GoalEvent.Accept, ActionStatus.STATUS_ACCEPTED),
        (ActionStatus.STATUS_UNKNOWN, GoalEvent.Reject, ActionStatus.STATUS_ABORTED),
        (ActionStatus.STATUS_ACCEPTED, GoalEvent.Execute, ActionStatus.STATUS_EXECUTING),
        (ActionStatus.STATUS_ACCEPTED, GoalEvent.CancelRequest, ActionStatus.STATUS_CANCELING),
        (ActionStatus.STATUS_EXECUTING, GoalEvent.Succeed, ActionStatus.STATUS_SUCCEEDED),
        (ActionStatus.STATUS_EXECUTING, GoalEvent.Abort, ActionStatus.STATUS_ABORTED),
        (ActionStatus.STATUS_EXECUTING, GoalEvent.CancelRequest, ActionStatus.STATUS_CANCELING),
        (ActionStatus.STATUS_CANCELING, GoalEvent.Canceled, ActionStatus.STATUS_CANCELED),
        (ActionStatus.STATUS_CANCELING, GoalEvent.Succeed, ActionStatus.STATUS_SUCCEEDED),
        (ActionStatus.STATUS_CANCELING, GoalEvent.Abort, ActionStatus.STATUS_ABORTED),
    };

    public static IEnumerable<object[]> EveryStateAndEvent() =>
        from ActionStatus state in Enum.GetValues(typeof(ActionStatus))
        where state != ActionStatus.STATUS_NO_GOAL
        from GoalEvent trigger in Enum.GetValues(typeof(GoalEvent))
        select new object[] { state, trigger.ToString() };

    [Theory]
    [MemberData(nameof(EveryStateAndEvent))]
    public void Every_state_and_event_follows_action_msgs(ActionStatus state, string eventName)
    {
        var trigger = (GoalEvent)Enum.Parse(typeof(GoalEvent), eventName);
        var machine = new GoalStateMachine<ActionStatus, GoalEvent>(GoalTransitions.Table, state);
        (ActionStatus From, GoalEvent Event, ActionStatus To)? expected = Legal.Cast<(ActionStatus, GoalEvent, ActionStatus)?>()
            .FirstOrDefault(t => t!.Value.Item1 == state && t.Value.Item2 == trigger);

        bool fired = machine.TryFire(trigger, out ActionStatus from, out ActionStatus to);

        Assert.Equal(state, from);
        if (expected is { } legal)
        {
            Assert.True(fired, $"{trigger} from {state} must be allowed");
            Assert.Equal(legal.To, to);
            Assert.Equal(legal.To, machine.State);
        }
        else
        {
            Assert.False(fired, $"{trigger} from {state} must be refused");
            Assert.Equal(state, machine.State);
        }
    }

    [Fact]
    public void The_table_has_exactly_the_legal_transitions()
    {
        Assert.Equal(Legal.Length, GoalTransitions.Table.Count);
    }

    [Fact]
    public void Terminal_states_are_succeeded_canceled_and_aborted_only()
    {
        var terminal = Enum.GetValues(typeof(ActionStatus)).Cast<ActionStatus>().Where(GoalTransitions.IsTerminal).ToArray();
        Assert.Equal(new[] { ActionStatus.STATUS_SUCCEEDED, ActionStatus.STATUS_CANCELED, ActionStatus.STATUS_ABORTED }, terminal);
    }
}

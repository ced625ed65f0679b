namespace RosSharp.Tests.Actions.Ros1;

using System;
using System.Collections.Generic;
using System.Linq;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using Xunit;
using RosSharp.RosBridgeClient.Actionlib;

[TestKind(Kind.Unit)]
public class GoalTransitionsTests
{
    // actionlib's ServerGoalHandle, written out once more by hand so the table is checked against
    // an independent statement of it, not against itself.
    private static readonly Dictionary<(ActionStatus, GoalEvent), ActionStatus> Expected = new()
    {
        [(ActionStatus.PENDING, GoalEvent.Accept)] = ActionStatus.ACTIVE,
        [(ActionStatus.PENDING, GoalEvent.Reject)] = ActionStatus.REJECTED,
        [(ActionStatus.PENDING, GoalEvent.CancelRequest)] = ActionStatus.RECALLING,
        [(ActionStatus.PENDING, GoalEvent.Canceled)] = ActionStatus.RECALLED,
        [(ActionStatus.RECALLING, GoalEvent.Accept)] = ActionStatus.PREEMPTING,
        [(ActionStatus.RECALLING, GoalEvent.Reject)] = ActionStatus.REJECTED,
        [(ActionStatus.RECALLING, GoalEvent.Canceled)] = ActionStatus.RECALLED,
        [(ActionStatus.ACTIVE, GoalEvent.Succeed)] = ActionStatus.SUCCEEDED,
        [(ActionStatus.ACTIVE, GoalEvent.Abort)] = ActionStatus.ABORTED,
        [(ActionStatus.ACTIVE, GoalEvent.CancelRequest)] = ActionStatus.PREEMPTING,
        [(ActionStatus.ACTIVE, GoalEvent.Canceled)] = ActionStatus.PREEMPTED,
        [(ActionStatus.PREEMPTING, GoalEvent.Succeed)] = ActionStatus.SUCCEEDED,
        [(ActionStatus.PREEMPTING, GoalEvent.Abort)] = ActionStatus.ABORTED,
        [(ActionStatus.PREEMPTING, GoalEvent.Canceled)] = ActionStatus.PREEMPTED,
    };

    public static IEnumerable<object[]> EveryPair() =>
        from state in Enum.GetValues<ActionStatus>()
        where state != ActionStatus.NO_GOAL
        from trigger in Enum.GetValues<GoalEvent>()
        select new object[] { state, trigger.ToString() };

    [Theory]
    [MemberData(nameof(EveryPair))]
    public void Every_state_and_event_pair_either_reaches_actionlibs_state_or_is_refused_unchanged(ActionStatus state, string eventName)
    {
        // The event travels by name: the enum is internal, and a theory's parameters are public.
        var trigger = Enum.Parse<GoalEvent>(eventName);
        var machine = new GoalStateMachine<ActionStatus, GoalEvent>(GoalTransitions.Table, state);

        bool fired = machine.TryFire(trigger, out ActionStatus from, out ActionStatus to);

        Assert.Equal(state, from);
        if (Expected.TryGetValue((state, trigger), out ActionStatus expected))
        {
            Assert.True(fired, $"{trigger} from {state} should be legal");
            Assert.Equal(expected, to);
            Assert.Equal(expected, machine.State);
        }
        else
        {
            Assert.False(fired, $"{trigger} from {state} should be refused");
            Assert.Equal(state, to);
            Assert.Equal(state, machine.State);
        }
    }

    [Fact]
    public void The_table_has_exactly_actionlibs_fourteen_transitions()
    {
        Assert.Equal(Expected.OrderBy(e => e.Key.ToString()), GoalTransitions.Table.OrderBy(e => e.Key.ToString()));
    }

    [Fact]
    public void Terminal_states_have_no_way_out()
    {
        foreach (ActionStatus state in Enum.GetValues<ActionStatus>().Where(GoalTransitions.IsTerminal))
        {
            Assert.DoesNotContain(GoalTransitions.Table.Keys, key => key.From == state);
        }

        Assert.Equal(
            new[] { ActionStatus.PREEMPTED, ActionStatus.SUCCEEDED, ActionStatus.ABORTED, ActionStatus.REJECTED, ActionStatus.RECALLED, ActionStatus.LOST },
            Enum.GetValues<ActionStatus>().Where(GoalTransitions.IsTerminal));
    }

    [Fact]
    public void Reachability_spans_several_steps_and_never_goes_back()
    {
        Assert.True(GoalTransitions.CanReach(ActionStatus.PENDING, ActionStatus.PREEMPTING));
        Assert.True(GoalTransitions.CanReach(ActionStatus.PENDING, ActionStatus.SUCCEEDED));
        Assert.True(GoalTransitions.CanReach(ActionStatus.RECALLING, ActionStatus.PREEMPTED));
        Assert.False(GoalTransitions.CanReach(ActionStatus.ACTIVE, ActionStatus.PENDING));
        Assert.False(GoalTransitions.CanReach(ActionStatus.PREEMPTING, ActionStatus.ACTIVE));
        Assert.False(GoalTransitions.CanReach(ActionStatus.ACTIVE, ActionStatus.RECALLING));
    }

    [Fact]
    public void The_event_between_two_states_is_found_only_for_a_single_legal_step()
    {
        Assert.True(GoalTransitions.TryFindEvent(ActionStatus.ACTIVE, ActionStatus.SUCCEEDED, out GoalEvent trigger));
        Assert.Equal(GoalEvent.Succeed, trigger);
        Assert.True(GoalTransitions.TryFindEvent(ActionStatus.RECALLING, ActionStatus.PREEMPTING, out trigger));
        Assert.Equal(GoalEvent.Accept, trigger);
        Assert.False(GoalTransitions.TryFindEvent(ActionStatus.PENDING, ActionStatus.SUCCEEDED, out _));
    }
}

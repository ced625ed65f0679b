namespace RosSharp.RosBridgeClient.Actions.Ros1;

using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>actionlib's ten states in the words both dialects share (<see cref="GoalState"/>, <see cref="GoalOutcome"/>).</summary>
internal static class NeutralStatus
{
    public static GoalState State(ActionStatus status) => status switch
    {
        ActionStatus.ACTIVE => GoalState.Active,
        ActionStatus.PREEMPTING or ActionStatus.RECALLING => GoalState.Canceling,
        ActionStatus.SUCCEEDED => GoalState.Succeeded,
        ActionStatus.PREEMPTED or ActionStatus.RECALLED => GoalState.Canceled,
        ActionStatus.ABORTED => GoalState.Aborted,
        ActionStatus.REJECTED => GoalState.Rejected,
        ActionStatus.LOST => GoalState.Lost,
        _ => GoalState.Pending,
    };

    /// <summary>The outcome of a terminal status; a status that is not one (never a result's) reads as lost.</summary>
    public static GoalOutcome Outcome(ActionStatus status) =>
        Outcomes.Of(State(status), GoalOutcome.Lost);
}

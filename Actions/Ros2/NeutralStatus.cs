namespace RosSharp.RosBridgeClient.Actions.Ros2;

using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>The seven states of a ROS 2 goal in the words both dialects share (<see cref="GoalState"/>, <see cref="GoalOutcome"/>).</summary>
internal static class NeutralStatus
{
    public static GoalState State(ActionStatus status) => status switch
    {
        ActionStatus.STATUS_EXECUTING => GoalState.Active,
        ActionStatus.STATUS_CANCELING => GoalState.Canceling,
        ActionStatus.STATUS_SUCCEEDED => GoalState.Succeeded,
        ActionStatus.STATUS_CANCELED => GoalState.Canceled,
        ActionStatus.STATUS_ABORTED => GoalState.Aborted,
        _ => GoalState.Pending,
    };

    /// <summary>The outcome of a terminal status; a status that is not one (never a result's) reads as aborted, as rosbridge reports a goal that could not go on.</summary>
    public static GoalOutcome Outcome(ActionStatus status) =>
        Outcomes.Of(State(status), GoalOutcome.Aborted);
}

namespace RosSharp.RosBridgeClient.Actions;

/// <summary>How a goal ended, in words both dialects share: the terminal values of <see cref="GoalState"/>.</summary>
public enum GoalOutcome
{
    /// <summary>Achieved.</summary>
    Succeeded = GoalState.Succeeded,

    /// <summary>Ended by a cancel: ROS 1 preempted or recalled; ROS 2 canceled.</summary>
    Canceled = GoalState.Canceled,

    /// <summary>Ended by the server without success; in ROS 2 also a refused goal, or one cut off by a lost connection.</summary>
    Aborted = GoalState.Aborted,

    /// <summary>Refused before it was taken on (ROS 1 only).</summary>
    Rejected = GoalState.Rejected,

    /// <summary>The client could not learn the end: no server, a lost connection (ROS 1 only).</summary>
    Lost = GoalState.Lost,
}

namespace RosSharp.RosBridgeClient.Actions;

/// <summary>
/// Where a goal stands, in words both dialects share. Each dialect's own status (ROS 1
/// actionlib's ten states, ROS 2's seven) stays on its concrete types; this is what code written
/// for either dialect can rely on.
/// </summary>
public enum GoalState
{
    /// <summary>Not yet known to be under way: ROS 1 pending; ROS 2 unknown or accepted.</summary>
    Pending,

    /// <summary>Being worked on: ROS 1 active; ROS 2 executing.</summary>
    Active,

    /// <summary>A cancel was asked for and the goal has not ended yet: ROS 1 preempting or recalling; ROS 2 canceling.</summary>
    Canceling,

    /// <summary>Achieved (terminal).</summary>
    Succeeded,

    /// <summary>Ended by a cancel (terminal): ROS 1 preempted or recalled; ROS 2 canceled.</summary>
    Canceled,

    /// <summary>Ended by the server without success (terminal). A ROS 2 goal refused by its server, or cut off by a lost connection, ends so too.</summary>
    Aborted,

    /// <summary>Refused before it was taken on (terminal; ROS 1 only: rosbridge reports a refused ROS 2 goal as aborted).</summary>
    Rejected,

    /// <summary>The client could not learn the goal's end: no server, a lost connection (terminal; ROS 1 only).</summary>
    Lost,
}

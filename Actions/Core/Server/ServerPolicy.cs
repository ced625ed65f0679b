namespace RosSharp.RosBridgeClient.Actions.Core;

/// <summary>How a server core treats goals that arrive while others are under way.</summary>
internal enum ServerPolicy
{
    /// <summary>Every goal is handed over at once; they run side by side.</summary>
    Concurrent,

    /// <summary>
    /// actionlib's SimpleActionServer: one goal at a time; a newer goal preempts the current one
    /// and replaces the one waiting; a goal stamped before the current or waiting one is canceled.
    /// </summary>
    Simple,

    /// <summary>ROS#'s ROS 2 server: one goal at a time, the others waiting their turn in arrival order.</summary>
    Queued,
}

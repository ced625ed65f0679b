namespace RosSharp.RosBridgeClient.Actions.Core;

using System;

/// <summary>
/// What a dialect publishes about its goals besides their results and feedback, and what it keeps
/// to do so: actionlib's status array, which lists ended goals for a while and cancels for goals
/// not seen yet. A dialect without one (ROS 2 through rosbridge) gives the core none, and the
/// core forgets a goal as it ends and ignores a cancel for a goal it does not know.
/// </summary>
/// <remarks>
/// The core calls it from its owner loop only, and the implementation touches the goal table
/// only there (its timers post back through <see cref="IServerStatusHost{TState, TEvent}.Post"/>),
/// so it needs no lock.
/// </remarks>
internal interface IServerStatus<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    /// <summary>Whether an ended goal stays in the goal table (the status forgets it later, through the host).</summary>
    bool KeepsEnded { get; }

    /// <summary>Called once, as the core is made, before any other member.</summary>
    void Attach(IServerStatusHost<TState, TEvent> host);

    /// <summary>The server started: periodic publication begins.</summary>
    void Start();

    /// <summary>A goal changed state, or a cancel came, while the server takes goals.</summary>
    void Changed();

    /// <summary>Publish now: the user asked, or the connection came back.</summary>
    void PublishNow();

    /// <summary>The socket is gone for good: the timers stop.</summary>
    void Quiet();

    /// <summary>The server stopped, every goal ended: the timers stop and the last publication goes out.</summary>
    void Stopped();

    /// <summary>A goal has arrived: whether a cancel for it came first (the core then cancels it at once).</summary>
    bool TakeCancelFor(string goalId);

    /// <summary>A cancel for a goal not in the table: whether it is kept for that goal; the core logs it as ignored otherwise.</summary>
    bool KeepCancel(string goalId, long stamp);
}

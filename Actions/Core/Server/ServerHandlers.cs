namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Threading.Tasks;

/// <summary>
/// The user's side of a server core: either a hand-driven face (<see cref="HandOver"/>,
/// <see cref="CancelRequested"/>) or an execute delegate (<see cref="Execute"/>, with an optional
/// <see cref="Admit"/>). The core never calls any of them on its loop: hooks run one at a time
/// on the server's user queue, execute delegates on the thread pool.
/// </summary>
internal sealed class ServerHandlers<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    /// <summary>Takes a goal whose turn has come; it moves the goal on through decisions.</summary>
    public Action<ServerGoal<TState, TEvent>>? HandOver { get; init; }

    /// <summary>Sees each cancel of a goal handed over, with the state it led to.</summary>
    public Action<ServerGoal<TState, TEvent>, TState>? CancelRequested { get; init; }

    /// <summary>Does the work of one goal; its outcome ends the goal (see <see cref="GoalExecution"/>).</summary>
    public Func<ServerGoal<TState, TEvent>, Task<object?>>? Execute { get; init; }

    /// <summary>Returns <c>null</c> to take a goal on, or why it is rejected.</summary>
    public Func<ServerGoal<TState, TEvent>, string?>? Admit { get; init; }

    /// <summary>Whether <see cref="Admit"/> runs when the goal's turn comes (ROS 2) rather than as it arrives, before the policy (ROS 1).</summary>
    public bool AdmitAtHandOver { get; init; }
}

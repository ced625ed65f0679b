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

    /// <summary>Handlers for execute delegates written against a dialect's face (its <c>GoalContext</c>, the goal's <see cref="ServerGoal{TState, TEvent}.Face"/>).</summary>
    public static ServerHandlers<TState, TEvent> Managed<TFace, TResult>(
        Func<TFace, Task<TResult>> execute,
        Func<TFace, string?>? admit,
        bool admitAtHandOver)
        where TFace : class => new()
        {
            Execute = async goal => await execute(FaceOf<TFace>(goal)).ConfigureAwait(false),
            Admit = admit is null ? null : goal => admit(FaceOf<TFace>(goal)),
            AdmitAtHandOver = admitAtHandOver,
        };

    /// <summary>Handlers for a hand-driven face: hooks written against a dialect's <c>GoalContext</c>.</summary>
    public static ServerHandlers<TState, TEvent> HandDriven<TFace>(Action<TFace> onGoal, Action<TFace, TState>? onCancelRequested)
        where TFace : class => new()
        {
            HandOver = goal => onGoal(FaceOf<TFace>(goal)),
            CancelRequested = onCancelRequested is null ? null : (goal, reached) => onCancelRequested(FaceOf<TFace>(goal), reached),
        };

    private static TFace FaceOf<TFace>(ServerGoal<TState, TEvent> goal)
        where TFace : class => (TFace)goal.Face!;
}

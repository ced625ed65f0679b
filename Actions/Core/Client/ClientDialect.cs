namespace RosSharp.RosBridgeClient.Actions.Core;

using System;

/// <summary>
/// What a client-side goal engine must know of a dialect: where a goal starts, which states end
/// it, which report is newer than what it knows, and what each way of ending locally means.
/// ROS 1 (actionlib topics) and ROS 2 (rosbridge's action operations) each give one.
/// </summary>
/// <typeparam name="TState">The dialect's goal states.</typeparam>
internal sealed class ClientDialect<TState>
    where TState : struct, Enum
{
    /// <summary>Where a goal stands when it is sent (ROS 1 PENDING, ROS 2 UNKNOWN).</summary>
    public TState Initial { get; init; }

    /// <summary>Whether a state ends a goal.</summary>
    public Func<TState, bool> IsTerminal { get; init; } = null!;

    /// <summary>Whether a goal in the first state can later be in the second: a report it cannot reach is older than what is known, and is ignored.</summary>
    public Func<TState, TState, bool> CanReach { get; init; } = null!;

    /// <summary>How a goal ends when the client cannot learn its end (a drop, no server, disposal): ROS 1 LOST, ROS 2 ABORTED.</summary>
    public TState Lost { get; init; }

    /// <summary>How a goal canceled before it was sent ends (ROS 1 RECALLED).</summary>
    public TState Recalled { get; init; }

    /// <summary>The state a cancel puts a live goal in on this side, when the dialect's server reports none (ROS 2 CANCELING); <c>null</c> when the server reports it (ROS 1).</summary>
    public TState? CancelRequested { get; init; }

    /// <summary>The state a feedback without a status implies (ROS 2 EXECUTING); <c>null</c> when feedback carries its status (ROS 1).</summary>
    public TState? FeedbackImplies { get; init; }

    /// <summary>
    /// Whether goals wait for the server to be heard (a status array, ROS 1) before they are
    /// sent, end LOST when it stays silent, and may not be sent while the socket reconnects.
    /// </summary>
    public bool WaitsForServer { get; init; }

    /// <summary>What a result's reported state and text mean as an end (a result whose state is no end is the server's defect).</summary>
    public Func<TState, string, (TState State, string Text)> EndOfResult { get; init; } = null!;

    /// <summary>Why a goal ended <see cref="Lost"/> unsent: no server was heard within the server timeout.</summary>
    public string NoServer { get; init; } = "no action server answered";

    /// <summary>Why live goals ended <see cref="Lost"/>: the server went silent for the given time.</summary>
    public Func<TimeSpan, string> Silent { get; init; } = silence => $"the action server was silent for {silence.TotalSeconds:0.###} s";

    /// <summary>Why a goal ended <see cref="Lost"/>: the server stopped listing it (its id given).</summary>
    public Func<string, string> NoLongerListed { get; init; } = id => $"the action server no longer lists goal {id}";
}

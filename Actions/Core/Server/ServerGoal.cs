namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// One goal in a server core's table. Its owner loop alone changes it; the members other threads
/// read (state, text, whether a cancel was asked for) are published with each change.
/// </summary>
internal sealed class ServerGoal<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    private readonly CancellationTokenSource canceled = new();
    private readonly TaskCompletionSource<TState> completion = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private string text = "";
    private int cancelRequested;

    /// <param name="id">The goal's id, unique among the server's goals.</param>
    /// <param name="stamp">Its stamp, nanoseconds since the epoch (0: none).</param>
    /// <param name="dialect">Whose table it follows.</param>
    public ServerGoal(string id, long stamp, ServerDialect<TState, TEvent> dialect)
    {
        Id = id;
        Stamp = stamp;
        Machine = new GoalStateMachine<TState, TEvent>(dialect.Table, dialect.Initial);
    }

    public string Id { get; }

    public long Stamp { get; }

    /// <summary>The dialect's face of the goal (its <c>GoalContext</c>), set once by whoever made the goal.</summary>
    public object? Face { get; set; }

    public TState State => Machine.State;

    /// <summary>The text of the last transition that had one, as actionlib's status array carries it.</summary>
    public string Text
    {
        get => Volatile.Read(ref text);
        internal set => Volatile.Write(ref text, value);
    }

    /// <summary>Whether a cancel was asked for (or the goal was ended from outside), so an <see cref="OperationCanceledException"/> from its handler is no failure.</summary>
    public bool IsCancelRequested => Volatile.Read(ref cancelRequested) == 1;

    /// <summary>Fires (on the thread pool) when a cancel is asked for or the goal is ended from outside.</summary>
    public CancellationToken Token => canceled.Token;

    /// <summary>Completes with the terminal state once the result was published.</summary>
    public Task<TState> Completion => completion.Task;

    internal GoalStateMachine<TState, TEvent> Machine { get; }

    // Owned by the loop.
    internal bool HandedOver { get; set; }

    internal bool CancelPending { get; set; }

    internal long EndedAt { get; set; }

    internal void MarkCancelRequested() => Volatile.Write(ref cancelRequested, 1);

    /// <summary>Fires the token off the loop: its callbacks are user code that may block.</summary>
    internal void FireToken() => ThreadPool.QueueUserWorkItem(static s => ((CancellationTokenSource)s!).Cancel(), canceled);

    internal void Complete(TState terminal) => completion.TrySetResult(terminal);
}

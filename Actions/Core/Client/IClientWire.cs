namespace RosSharp.RosBridgeClient.Actions.Core;

using System.Threading.Tasks;

/// <summary>
/// The dialect's wire under a <see cref="ClientEngine{TState, TGoal, TFeedback, TResult}"/>: what
/// the engine asks of the connection. Everything the wire hears it posts back to the engine as
/// events; it keeps no goal state of its own.
/// </summary>
internal interface IClientWire<TState, TGoal, TFeedback, TResult>
    where TState : struct, System.Enum
    where TResult : class
{
    /// <summary>The number of the connection open now (see <c>RosSocket.ConnectionNumber</c>).</summary>
    int ConnectionNumber { get; }

    /// <summary>Whether the connection is open now.</summary>
    bool IsConnected { get; }

    /// <summary>Subscribes and advertises; from now on the wire posts what it hears to <paramref name="engine"/>. Called once, on the caller's thread.</summary>
    void Start(ClientEngine<TState, TGoal, TFeedback, TResult> engine);

    /// <summary>
    /// Sends a goal; returns why it cannot be sent (the engine ends it with that), or <c>null</c>.
    /// A goal caught unsent by a break is posted back later with <c>PostSendFailed</c>.
    /// </summary>
    string? Send(ClientGoal<TState, TGoal, TFeedback, TResult> goal);

    /// <summary>Sends a cancel; completes when it was written.</summary>
    Task Cancel(CancelRequest request);

    /// <summary>Withdraws what <see cref="Start"/> set up.</summary>
    void Stop();
}

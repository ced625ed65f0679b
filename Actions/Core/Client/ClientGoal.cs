namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Threading;

/// <summary>
/// One goal of a client engine. Its fields are the engine's, touched only on its loop, except
/// <see cref="Ended"/>, which the wire's writer reads to drop a goal that ended before it left.
/// </summary>
internal sealed class ClientGoal<TState, TGoal, TFeedback, TResult>
    where TState : struct, Enum
    where TResult : class
{
    private int ended;

    public ClientGoal(string id, DateTime stamp, TGoal payload, IClientGoalReceiver<TState, TFeedback, TResult> receiver, SerialQueue queue, TState initial)
    {
        Id = id;
        Stamp = stamp;
        Payload = payload;
        Receiver = receiver;
        Queue = queue;
        State = initial;
    }

    public string Id { get; }

    /// <summary>When it was sent (UTC); what a cancel by time compares.</summary>
    public DateTime Stamp { get; }

    /// <summary>What the wire sends.</summary>
    public TGoal Payload { get; }

    public IClientGoalReceiver<TState, TFeedback, TResult> Receiver { get; }

    /// <summary>The goal's own queue: its receiver hears of it there, in order.</summary>
    public SerialQueue Queue { get; }

    /// <summary>Whether the goal has ended (set once, by the engine; read by any thread).</summary>
    public bool Ended => Volatile.Read(ref ended) != 0;

    /// <summary>Whether it has been handed to the wire.</summary>
    public bool Sent { get; set; }

    /// <summary>Where the engine knows it stands.</summary>
    public TState State { get; set; }

    /// <summary>Whether the server has listed it in a status report.</summary>
    public bool Listed { get; set; }

    /// <summary>Since when (the engine's clock) a server that listed it has not; 0 while listed.</summary>
    public long MissingSince { get; set; }

    /// <summary>Since when (the engine's clock) an unsent goal waits for a server on an open connection; 0 while the connection is not open.</summary>
    public long WaitingSince { get; set; }

    /// <summary>Marks the goal ended; <c>false</c> if it was already.</summary>
    public bool MarkEnded() => Interlocked.Exchange(ref ended, 1) == 0;
}

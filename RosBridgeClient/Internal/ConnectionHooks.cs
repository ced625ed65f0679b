namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// What the connection's lifecycle asks of the socket that owns it: the socket's registries,
/// events and calls stay there, and the lifecycle reaches them only through these.
/// </summary>
internal sealed class ConnectionHooks
{
    public ConnectionHooks(
        Action<RosSocketState> stateChanged,
        Action<RosConnectionException> lost,
        Action<RosConnectionException> ended,
        Action<byte[]> received,
        Func<TimeSpan, CancellationToken, Task> pingAsync)
    {
        StateChanged = stateChanged;
        Lost = lost;
        Ended = ended;
        Received = received;
        PingAsync = pingAsync;
    }

    /// <summary>Told each new state, under no lock; it must post user code elsewhere.</summary>
    public Action<RosSocketState> StateChanged { get; }

    /// <summary>An open connection broke and a new one is being opened: fail what was in flight and tell the user.</summary>
    public Action<RosConnectionException> Lost { get; }

    /// <summary>The socket closed: fail what still waits on it.</summary>
    public Action<RosConnectionException> Ended { get; }

    /// <summary>Hands one received frame on; it must not block.</summary>
    public Action<byte[]> Received { get; }

    /// <summary>A round trip through the writer that the bridge must answer within the given time.</summary>
    public Func<TimeSpan, CancellationToken, Task> PingAsync { get; }
}

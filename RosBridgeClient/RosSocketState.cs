namespace RosSharp.RosBridgeClient;

/// <summary>Where a <see cref="RosSocket"/>'s connection stands.</summary>
public enum RosSocketState
{
    /// <summary>Not connected yet, and no attempt is under way.</summary>
    Disconnected,

    /// <summary>Opening the connection.</summary>
    Connecting,

    /// <summary>Open: messages flow.</summary>
    Connected,

    /// <summary>Closed by the user, by the server, or after a failed connect. Nothing more is sent.</summary>
    Closed,

    /// <summary>
    /// The connection broke and the socket is opening a new one (see <see cref="RosSocketOptions.Reconnect"/>).
    /// What was in flight has failed; new messages wait, within <see cref="ReconnectOptions.MaxQueuedPublishes"/>.
    /// </summary>
    Reconnecting,
}

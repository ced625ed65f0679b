namespace RosSharp.RosBridgeClient.Protocols;

/// <summary>
/// An optional capability of an <see cref="IProtocol"/>: it tells how the server ended the last
/// connection. A <see cref="RosSocket"/> asks a transport that implements this when a connection
/// ends while it waits to learn whether its <c>auth</c> was accepted: a close with 1008 (policy
/// violation) or without a status is then the bridge's refusal, and the socket fails with that
/// reason instead of reconnecting, while a server going away or full (1001, 1012, 1013) is a lost
/// connection like any other. A transport that does not implement it cannot tell these apart, so
/// with it any close in that wait is taken for a refusal.
/// </summary>
/// <remarks><see cref="WebSocketNetProtocol"/> and <see cref="WebSocketSharpProtocol"/> implement it.</remarks>
public interface IServerCloseReport
{
    /// <summary>
    /// The WebSocket close status of the current connection's end: the server's code, 1005 when
    /// its close frame had none, 1006 when the connection ended without one; <c>null</c> until it
    /// ends. A new connection starts again at <c>null</c>.
    /// </summary>
    int? LastCloseStatus { get; }

    /// <summary>The reason in the server's close frame on the current connection's end; <c>null</c> when there was none.</summary>
    string? LastCloseReason { get; }
}

namespace RosSharp.RosBridgeClient.Internal;

/// <summary>
/// A built-in transport that tells how the server ended the last connection. Internal so that
/// <see cref="Protocols.IProtocol"/> stays as user transports implement it; a
/// <see cref="RosSocket"/> asks the transports that implement this, for example whether a close
/// right after an <c>auth</c> was a refusal (1008, or rosbridge's close without a status) or a
/// server going away or full (1001, 1012, 1013).
/// </summary>
internal interface IServerCloseReport
{
    /// <summary>
    /// The WebSocket close status of the current connection's end: the server's code, 1005 when
    /// its close frame had none, 1006 when the connection ended without one; <c>null</c> until it ends.
    /// </summary>
    int? LastCloseStatus { get; }

    /// <summary>The reason in the server's close frame on the current connection's end; <c>null</c> when there was none.</summary>
    string? LastCloseReason { get; }
}

namespace RosSharp.RosBridgeClient.Internal;

using System;

/// <summary>
/// A built-in transport that takes the socket's size limit for what it receives. Internal so
/// that <see cref="Protocols.IProtocol"/> stays as user transports implement it; a
/// <see cref="RosSocket"/> hands the limit to the transports that implement this.
/// </summary>
internal interface IBoundedReceiver
{
    /// <summary>
    /// Sets the largest message, in bytes, that the transport hands over; a larger one is skipped
    /// and <paramref name="skipped"/> is told in words that name its size.
    /// </summary>
    void Limit(long maxBytes, Action<string> skipped);
}

namespace RosSharp.RosBridgeClient.Protocols;

using System;

/// <summary>
/// An optional capability of an <see cref="IProtocol"/>: it takes the socket's size limit for
/// what it receives. A <see cref="RosSocket"/> hands <see cref="RosSocketOptions.MaxMessageSize"/>
/// to a transport that implements this once, when it is constructed, before any connection; a
/// transport that does not hands over every message, whatever its size, as before.
/// </summary>
/// <remarks>
/// Enforcing the limit in the transport lets it skip an oversized message while reading it,
/// without ever holding the whole of it. <see cref="WebSocketNetProtocol"/> and
/// <see cref="WebSocketSharpProtocol"/> implement it.
/// </remarks>
public interface IBoundedReceiver
{
    /// <summary>
    /// Sets the largest message, in bytes, that the transport hands over; a larger one is skipped
    /// (<see cref="IProtocol.ReceiveAsync"/> goes on to the next) and <paramref name="skipped"/> is
    /// told in words that name its size.
    /// </summary>
    /// <param name="maxBytes">The largest message handed over, in bytes.</param>
    /// <param name="skipped">Called with a description of each message skipped, on the receiving thread; it only logs.</param>
    void Limit(long maxBytes, Action<string> skipped);
}

namespace RosSharp.RosBridgeClient.Protocols;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// A message transport to a rosbridge server: whole messages in both directions, UTF-8 JSON text
/// out, JSON text or binary CBOR in.
/// A <see cref="RosSocket"/> calls <see cref="SendAsync"/> from one writer at a time and
/// <see cref="ReceiveAsync"/> from one reader at a time, so implementations need not lock.
/// </summary>
/// <remarks>
/// A transport may also implement optional capabilities, which a socket looks for by interface:
/// <see cref="IBatchingSender"/> (several small messages per socket write),
/// <see cref="IBoundedReceiver"/> (the socket's size limit on what it receives),
/// <see cref="IServerCloseReport"/> (how the server closed, to tell a refused <c>auth</c> from a
/// server going away) and <see cref="INonRetainingSender"/> (pooled publish buffers).
/// </remarks>
public interface IProtocol : IAsyncDisposable
{
    /// <summary>The server's address.</summary>
    Uri Uri { get; }

    /// <summary>Whether the connection is open.</summary>
    bool IsAlive { get; }

    /// <summary>
    /// Opens the connection. With <see cref="RosSocketOptions.Reconnect"/> on, a socket calls this
    /// again after the connection ended (never while it is open); the transport then opens a new
    /// one. <see cref="WebSocketNetProtocol"/> does; a transport that cannot fails the attempt.
    /// </summary>
    /// <exception cref="RosConnectionException">The server cannot be reached; the message names the address and the cause.</exception>
    Task ConnectAsync(CancellationToken cancellationToken);

    /// <summary>Sends one text message (UTF-8 JSON), in as many frames as it takes.</summary>
    Task SendAsync(ReadOnlyMemory<byte> utf8Text, CancellationToken cancellationToken);

    /// <summary>
    /// Receives the next whole message, text or binary, or <c>null</c> once the connection has
    /// closed. Binary frames must be handed over too: rosbridge sends subscriptions with
    /// <c>compression</c> <c>cbor</c> or <c>cbor-raw</c> as binary CBOR frames, which
    /// <see cref="RosSocket"/> tells from JSON text by their first byte.
    /// </summary>
    Task<byte[]?> ReceiveAsync(CancellationToken cancellationToken);

    /// <summary>Closes the connection politely, waiting at most until <paramref name="cancellationToken"/> fires.</summary>
    Task CloseAsync(CancellationToken cancellationToken);
}

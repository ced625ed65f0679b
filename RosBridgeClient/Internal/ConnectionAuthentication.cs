namespace RosSharp.RosBridgeClient.Internal;

using System;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// The <c>auth</c> a socket sends first on a connection. rosbridge authenticates each connection
/// on its own (ROS 1's handlers start every one unauthenticated and close it at the first message
/// that is not a valid <c>auth</c>), so a connection that replaces a broken one must authenticate
/// again before anything is replayed on it.
/// </summary>
internal sealed class ConnectionAuthentication
{
    private readonly Func<Authentication>? create;
    private readonly ISerializer serializer;
    private Authentication? sent;
    private int writtenFirstOn;

    /// <param name="create">Makes a fresh <c>auth</c> for every connection (<see cref="RosSocketOptions.Authenticate"/>); <c>null</c> when the user authenticates by hand.</param>
    /// <param name="serializer">The socket's serializer.</param>
    public ConnectionAuthentication(Func<Authentication>? create, ISerializer serializer)
    {
        this.create = create;
        this.serializer = serializer;
    }

    /// <summary>Whether the socket authenticates each connection itself, before anything else is written on it.</summary>
    public bool Automatic => create is not null;

    /// <summary>Notes an <c>auth</c> the user sent by hand, to send again on the next connections.</summary>
    public void Remember(Authentication authentication) => System.Threading.Volatile.Write(ref sent, authentication);

    /// <summary>
    /// The <c>auth</c> to write first on a new connection, or <c>null</c> when there is none: a fresh
    /// one on every connection when the socket makes them, else, on a connection that replaces a
    /// broken one, the one the user sent. The same one again is accepted only while the bridge's
    /// rules allow it (rosauth: within 5 s of its <c>t</c>; this project's bridge: never).
    /// </summary>
    /// <exception cref="Exception">Whatever <see cref="RosSocketOptions.Authenticate"/> threw.</exception>
    /// <param name="replacesBroken">Whether the connection replaces a broken one.</param>
    /// <param name="number">The connection's number, kept when an <c>auth</c> is returned (see <see cref="WrittenFirstOn"/>).</param>
    public byte[]? ForConnection(bool replacesBroken, int number)
    {
        Authentication? authentication = create is not null ? create() ?? throw new InvalidOperationException("RosSocketOptions.Authenticate returned null.")
            : replacesBroken ? System.Threading.Volatile.Read(ref sent)
            : null;
        if (authentication is null)
        {
            return null;
        }

        System.Threading.Volatile.Write(ref writtenFirstOn, number);
        return serializer.Serialize(authentication);
    }

    /// <summary>
    /// Whether connection <paramref name="number"/> began with an <c>auth</c> of this: one the user
    /// queued by hand must not follow it there again (a bridge refuses a second copy), for example
    /// one sent while reconnecting, which the new connection already sent first.
    /// </summary>
    public bool WrittenFirstOn(int number) => System.Threading.Volatile.Read(ref writtenFirstOn) == number;
}

namespace RosSharp.RosBridgeClient;

using System;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>How a <see cref="RosSocket"/> behaves. Immutable; derive variants with <c>with</c>.</summary>
public sealed record RosSocketOptions
{
    /// <summary>The defaults: System.Text.Json, no logging, connect on construction, 10 s to connect, 30 s per service call, a silent server lost after 35 s, no reconnect.</summary>
    public static RosSocketOptions Default { get; } = new();

    /// <summary>The JSON serializer; <see cref="MicrosoftSerializer"/> unless set.</summary>
    public ISerializer Serializer { get; init; } = MicrosoftSerializer.Instance;

    /// <summary>A structured logger; none unless set.</summary>
    public ILogger? Logger { get; init; }

    /// <summary>A line-of-text logger, as ROS# takes it; none unless set.</summary>
    public Log? Log { get; init; }

    /// <summary>
    /// How long after a warning about bad input from the bridge (a malformed frame, a stray
    /// fragment) others of the same kind are only counted; the next one after it is preceded by
    /// "… and N more like it", and counts still held back are logged at close. Zero logs every one.
    /// </summary>
    public TimeSpan RepeatedWarningInterval { get; init; } = TimeSpan.FromSeconds(10);

    /// <summary>
    /// Whether the constructor starts connecting at once, as ROS# does. Messages sent before the
    /// connection opens wait for it. <see cref="RosSocket.ConnectAsync"/> awaits the same attempt.
    /// </summary>
    public bool AutoConnect { get; init; } = true;

    /// <summary>How long a connection attempt may take.</summary>
    public TimeSpan ConnectTimeout { get; init; } = TimeSpan.FromSeconds(10);

    /// <summary>How long a service call waits for its response unless the call says otherwise.</summary>
    public TimeSpan ServiceCallTimeout { get; init; } = TimeSpan.FromSeconds(30);

    /// <summary>
    /// The largest message, in characters, that may be reassembled from <c>fragment</c>s or
    /// unpacked from a <c>png</c> message; for fragments it bounds the characters buffered over all
    /// unfinished series together. The built-in transports also skip, with a warning that names
    /// its size, any message received that is longer than this many bytes:
    /// <see cref="Protocols.WebSocketNetProtocol"/> while reading it, without buffering it;
    /// <see cref="Protocols.WebSocketSharpProtocol"/> only after websocket-sharp has assembled it;
    /// a socket drops one that any other <see cref="Protocols.IProtocol"/> hands it before parsing it.
    /// </summary>
    public long MaxMessageSize { get; init; } = 64L * 1024 * 1024;

    /// <summary>
    /// The longest message, in characters of its JSON text, sent in one WebSocket frame; a longer
    /// one goes out as <c>fragment</c> operations of at most this many characters each, which
    /// rosbridge reassembles. 3,000,000 unless set: rosbridge_server's Tornado refuses messages
    /// over 10 MiB and closes the connection, and 3,000,000 characters stay under that even when
    /// each takes 3 bytes of UTF-8 (a slice's JSON escaping adds no more than that).
    /// <c>null</c> sends every message whole.
    /// </summary>
    public int? FragmentSize { get; init; } = 3_000_000;

    /// <summary>
    /// The most bytes of publishes that wait in the socket's outgoing queue for the connection to
    /// take them; 16 MiB unless set. A publish counts the buffer that holds its JSON (with the
    /// built-in transports and serializer, a pooled one, up to twice its length). When the queue is
    /// full, <see cref="RosSocket.PublishAsync"/> waits for room and <see cref="RosSocket.Publish"/>
    /// waits at most <see cref="PublishWaitWhenFull"/>, then drops the oldest plain publishes; action
    /// feedback (<see cref="RosSocket.SendActionFeedback"/>) counts too and never waits.
    /// Nothing else counts against it or is ever dropped: advertisements, subscriptions, service
    /// calls and responses, actions' goals, cancels and results, and auth always go out, in order
    /// with the publishes. One publish larger than this still goes out, alone in the queue.
    /// </summary>
    public long MaxQueuedPublishBytes { get; init; } = 16L * 1024 * 1024;

    /// <summary>
    /// How long <see cref="RosSocket.Publish"/> blocks its caller for room when the outgoing queue is
    /// full (see <see cref="MaxQueuedPublishBytes"/>) before it drops the oldest queued plain
    /// publishes instead; 5 s unless set, so a connection that is only slow loses nothing and a
    /// publishing loop runs at its pace. After one such wait has run out, later publishes drop at
    /// once until the connection takes a message again. <see cref="TimeSpan.Zero"/> never blocks
    /// and drops the oldest at once — the choice for a caller that must not stall, such as a game
    /// loop's or a UI's main thread.
    /// </summary>
    public TimeSpan PublishWaitWhenFull { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>How long an incomplete <c>fragment</c> series is kept before it is dropped.</summary>
    public TimeSpan FragmentTimeout { get; init; } = TimeSpan.FromSeconds(30);

    /// <summary>
    /// Whether the socket reconnects after an open connection breaks, how it backs off, and what
    /// publishing does meanwhile; off unless set (<see cref="ReconnectOptions.Default"/>), use
    /// <see cref="ReconnectOptions.On"/> to turn it on.
    /// </summary>
    public ReconnectOptions Reconnect { get; init; } = ReconnectOptions.Default;

    /// <summary>
    /// How the socket notices a server that went silent without closing: on unless set (see
    /// <see cref="KeepAliveOptions.Default"/>), <see cref="KeepAliveOptions.Off"/> to turn it off.
    /// </summary>
    public KeepAliveOptions KeepAlive { get; init; } = KeepAliveOptions.Default;

    /// <summary>
    /// Makes the rosauth <c>auth</c> that the socket sends as the first message of every
    /// connection, the first and each one after a reconnect, before any replayed subscription or
    /// advertisement; none unless set. rosbridge authenticates each connection on its own and an
    /// <c>auth</c> is good once (this project's bridge refuses a copy; rosauth one older than 5 s),
    /// so it is called again for each connection, for example
    /// <c>() =&gt; RosAuthentication.Create(secret, client, dest, "user", TimeSpan.FromMinutes(1))</c>.
    /// A bridge that closes a connection before answering what followed its <c>auth</c> has
    /// refused it: the socket then closes, and <see cref="RosSocket.CloseReason"/> says so.
    /// </summary>
    public Func<Authentication>? Authenticate { get; init; }
}

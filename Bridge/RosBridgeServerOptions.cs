namespace RosSharp.Bridge;

using System;
using System.Globalization;
using System.Security.Cryptography.X509Certificates;
using Microsoft.Extensions.Logging;

/// <summary>How a <see cref="RosBridgeServer"/> listens and behaves. Immutable; derive variants with <c>with</c>.</summary>
public sealed record RosBridgeServerOptions
{
    /// <summary>The defaults: <c>ws://127.0.0.1:9090</c>, messages up to 64 MiB, 256 clients, no authentication, no logging.</summary>
    public static RosBridgeServerOptions Default { get; } = new();

    /// <summary>
    /// The address to listen on: an IP address (<c>127.0.0.1</c>, <c>0.0.0.0</c>, <c>::1</c>) or
    /// <c>localhost</c>. Loopback unless set, so a bridge started for tests or demos is not
    /// reachable from the network.
    /// </summary>
    public string Host { get; init; } = "127.0.0.1";

    /// <summary>The TCP port; 0 lets the operating system choose one, which <see cref="RosBridgeServer.Uri"/> then reports.</summary>
    public int Port { get; init; } = 9090;

    /// <summary>
    /// The largest message, in bytes, the bridge accepts from a client; a larger one is refused
    /// with a <c>status</c> error and the connection stays open. It bounds reassembled
    /// <c>fragment</c> series too.
    /// </summary>
    public long MaxMessageSize { get; init; } = 64L * 1024 * 1024;

    /// <summary>
    /// How many clients may be connected at once; the next one is accepted only to be closed at
    /// once with the reason (close status 1013, "try again later"), and a warning is logged. When
    /// <see cref="AuthenticationSecret"/> is set, only authenticated clients count: a connection
    /// waiting to authenticate holds one of <see cref="MaxPendingAuthentications"/> instead, and
    /// one that authenticates when all these are taken is closed the same way.
    /// </summary>
    public int MaxClients { get; init; } = 256;

    /// <summary>
    /// When <see cref="AuthenticationSecret"/> is set, how many connections may wait to
    /// authenticate at once, apart from <see cref="MaxClients"/>; the next is closed at once with
    /// status 1013 and the reason, and a warning is logged. Each waits at most
    /// <see cref="AuthenticationTimeout"/>, so idle unauthenticated sockets cannot take the places
    /// of clients that can authenticate.
    /// </summary>
    public int MaxPendingAuthentications { get; init; } = 64;

    /// <summary>
    /// When <see cref="AuthenticationSecret"/> is set, how long a connection may take to send a
    /// valid <c>auth</c>; one that has not by then is closed (status 1008, "authentication
    /// timeout") and a warning is logged. rosbridge_server has no such deadline.
    /// </summary>
    public TimeSpan AuthenticationTimeout { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>
    /// How long a connection may go without sending a frame before it is closed (status 1008,
    /// "idle") with a log line; <c>null</c> (the default): never. Off by default because a
    /// legitimate client may only listen: a subscriber sends nothing after its <c>subscribe</c>
    /// (WebSocket pongs do not count). Unauthenticated connections are bounded by
    /// <see cref="AuthenticationTimeout"/> anyway.
    /// </summary>
    public TimeSpan? IdleTimeout { get; init; }

    /// <summary>
    /// How many WebSocket connections one IP address may have open at once, authenticated or not;
    /// the next upgrade request from it is answered with HTTP 429 before it becomes a WebSocket,
    /// and a warning naming the address is logged. It also bounds the address's accepted TCP
    /// connections, each counted from accept to close whatever it does (a WebSocket, a request
    /// being sent, nothing at all), at this + 8, room to answer refused upgrades with their 429:
    /// past that, a new connection from the address is closed as soon as it is accepted, before
    /// any byte is read, and a warning is logged once per address and
    /// <see cref="RepeatedWarningInterval"/>. One address's half-open connections thus cannot fill
    /// <see cref="MaxHttpConnections"/> for everyone. Behind a reverse proxy every client has the
    /// proxy's address: raise this to <see cref="MaxClients"/> there.
    /// </summary>
    public int MaxConnectionsPerAddress { get; init; } = 64;

    /// <summary>
    /// How many TCP connections, from all addresses together, may be open at once that are not
    /// WebSockets (yet): sending their
    /// upgrade request or being answered (Kestrel's <c>MaxConcurrentConnections</c>, which stops
    /// counting a connection once it is upgraded); past it, new ones are closed as soon as they
    /// are accepted. Each is cut off by <see cref="RequestHeadersTimeout"/> or
    /// <see cref="KeepAliveTimeout"/>, so a flood of them delays new clients for seconds at most
    /// and never touches connected ones. Kestrel's limit on upgraded (WebSocket) connections is
    /// set to <see cref="MaxClients"/> + <see cref="MaxPendingAuthentications"/> + 32, room for
    /// refusals in flight, so that refusals below it are the bridge's own, with a reason.
    /// </summary>
    public int MaxHttpConnections { get; init; } = 256;

    /// <summary>
    /// How long a connection may take to send its HTTP upgrade request's headers (Kestrel's
    /// <c>RequestHeadersTimeout</c>), so half-sent requests are cut off; Kestrel's own default is 30 s.
    /// </summary>
    public TimeSpan RequestHeadersTimeout { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>
    /// How long a TCP connection may stay open without a request (Kestrel's
    /// <c>KeepAliveTimeout</c>), which also bounds one that connects and sends nothing; Kestrel's
    /// own default is 130 s. WebSocket connections are not affected.
    /// </summary>
    public TimeSpan KeepAliveTimeout { get; init; } = TimeSpan.FromSeconds(10);

    /// <summary>
    /// How many bytes of topic messages and action feedback may wait for one client (64 MiB
    /// unless set). Below it nothing is dropped, however many messages wait, so a burst to a
    /// client that reads as fast as it can arrives whole. Once a message would not fit, the
    /// queue is backed up until the client has taken everything that waited; meanwhile each
    /// subscription keeps its newest <c>queue_length</c> messages (when it set one ≥ 1, as
    /// rosbridge does), a message that does not fit takes the room of its own subscription's
    /// oldest ones, and ROS 2 action feedback keeps its newest 10 per action (ROS 2's keep-last
    /// 10). Drops are counted in <see cref="RosBridgeConnectionStatistics.DroppedMessages"/>,
    /// logged and told to the client as a <c>status</c> warning with the count, at most once per
    /// <see cref="RepeatedWarningInterval"/>. Messages that must not be lost — service calls and
    /// responses, action goals, cancels and results (ROS 1's included), status messages — are
    /// never dropped; they have an allowance of the same size of their own, and a client that
    /// lets that much of them pile up unread is disconnected.
    /// </summary>
    public long MaxSendQueueBytes { get; init; } = 64L * 1024 * 1024;

    /// <summary>
    /// How long, at most, the bridge stops reading a client's next message while what that
    /// client's last message queued for others (a publish for its subscribers, a call, a goal)
    /// holds a send queue past half of <see cref="MaxSendQueueBytes"/> (1 s unless set; zero
    /// never waits). This is backpressure: a plain loop of publish calls is slowed by TCP to the
    /// pace its subscribers read at, instead of outrunning them into drops; a subscriber that
    /// does not bring its queue down in time is not waited for again until it has (what comes
    /// for it meanwhile is dropped as <see cref="MaxSendQueueBytes"/> says), so a stalled client
    /// delays each sender once by this much, not for good. 1 s is some 100 times what a client
    /// reading as fast as it can needs to take one 1.4 MB image off a half-full queue, yet short
    /// enough that a stall costs a publisher one second.
    /// </summary>
    public TimeSpan SendQueueWait { get; init; } = TimeSpan.FromSeconds(1);

    /// <summary>
    /// The shared secret of the rosauth scheme. When set, every client must send a valid
    /// <c>auth</c> operation first; one that sends anything else first, a wrong MAC, or an
    /// expired <c>end</c> is disconnected and nothing it sent is relayed. An <c>auth</c> is good
    /// once: a copy of an accepted one (same client, rand and t) is refused likewise while its
    /// time is still good. Unset, no
    /// authentication is asked for and <c>auth</c> is accepted unchecked.
    /// </summary>
    public string? AuthenticationSecret { get; init; }

    /// <summary>How far an <c>auth</c> operation's time <c>t</c> may be from the bridge's clock, either way (rosauth allows 5 s).</summary>
    public TimeSpan AuthenticationClockSkew { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>
    /// The TLS certificate (with its private key) to serve <c>wss://</c> with. When neither this
    /// nor <see cref="CertificatePath"/> is set, the bridge serves plain <c>ws://</c>.
    /// </summary>
    public X509Certificate2? Certificate { get; init; }

    /// <summary>A PKCS#12 (<c>.pfx</c>/<c>.p12</c>) file holding the TLS certificate and its private key, to serve <c>wss://</c>.</summary>
    public string? CertificatePath { get; init; }

    /// <summary>The password of <see cref="CertificatePath"/>, if it has one.</summary>
    public string? CertificatePassword { get; init; }

    /// <summary>
    /// Whether the bridge answers <c>/rosapi/action_servers</c> as the rosapi node beside a real
    /// rosbridge does, listing the actions its clients advertise (on unless set). Off, a call to
    /// it is refused like a call to any service nobody offers — as on a real bridge started
    /// without rosapi.
    /// </summary>
    public bool Rosapi { get; init; } = true;

    /// <summary>
    /// The longest message, in characters of its JSON text, a client gets in one piece; a longer
    /// one goes out as <c>fragment</c> operations of this many characters, as rosbridge_server's
    /// <c>max_message_size</c> does (10,000,000 by default on ROS 2; unset on ROS 1, where nothing
    /// is fragmented unless asked). A client's <c>fragment_size</c>, in any message it sends,
    /// replaces this for its connection from then on, and a <c>null</c> one turns fragmenting off,
    /// as in rosbridge. <c>null</c> here: whole, unless a client asks.
    /// </summary>
    public int? FragmentSize { get; init; } = 10_000_000;

    /// <summary>How long an incomplete <c>fragment</c> series is kept before it is dropped.</summary>
    public TimeSpan FragmentTimeout { get; init; } = TimeSpan.FromSeconds(30);

    /// <summary>
    /// How long after a warning about a client's bad input (a malformed or refused operation, an
    /// oversized message) others of the same kind from that client are only counted; the next one
    /// after it is preceded by "… and N more like it", and counts still held back are logged when
    /// the client disconnects. The client still gets a <c>status</c> for each. Warnings about
    /// refused connections (the bridge full, too many waiting to authenticate, an address at its
    /// limit) are limited alike, per kind for the whole bridge. Zero logs every one.
    /// Messages dropped for a client (see <see cref="MaxSendQueueBytes"/>) are reported at most
    /// once per this interval too, with the count since the last report; the count left at the
    /// end of a burst is reported when the interval has passed (with zero, every drop is reported
    /// at once: to a client that has stopped reading, each report is one more message kept for it).
    /// </summary>
    public TimeSpan RepeatedWarningInterval { get; init; } = TimeSpan.FromSeconds(10);

    /// <summary>The logger for the bridge's own lines (connections, errors). When unset, one is made from <see cref="LoggerFactory"/>.</summary>
    public ILogger? Logger { get; init; }

    /// <summary>A logger factory for the bridge and its web host (Kestrel); no logging unless set.</summary>
    public ILoggerFactory? LoggerFactory { get; init; }

    /// <summary>Kestrel's limit on upgraded connections: room for every client and pending slot and for refusals in flight.</summary>
    internal long MaxUpgradedConnections => (long)MaxClients + MaxPendingAuthentications + 32;

    // The generated ToString would print the secret and the certificate password into any log line that shows the options.
    private bool PrintMembers(System.Text.StringBuilder builder)
    {
        builder.Append(CultureInfo.InvariantCulture, $"Host = {Host}, Port = {Port}, MaxMessageSize = {MaxMessageSize}, FragmentSize = {FragmentSize}, MaxClients = {MaxClients}, ");
        builder.Append(CultureInfo.InvariantCulture, $"MaxSendQueueBytes = {MaxSendQueueBytes}, SendQueueWait = {SendQueueWait}, ");
        builder.Append(CultureInfo.InvariantCulture, $"MaxPendingAuthentications = {MaxPendingAuthentications}, AuthenticationTimeout = {AuthenticationTimeout}, IdleTimeout = {(IdleTimeout is { } idle ? idle.ToString() : "off")}, ");
        builder.Append(CultureInfo.InvariantCulture, $"MaxConnectionsPerAddress = {MaxConnectionsPerAddress}, MaxHttpConnections = {MaxHttpConnections}, RequestHeadersTimeout = {RequestHeadersTimeout}, KeepAliveTimeout = {KeepAliveTimeout}, ");
        builder.Append(CultureInfo.InvariantCulture, $"Authentication = {(AuthenticationSecret is null ? "off" : "on")}, TLS = {(Certificate is null && CertificatePath is null ? "off" : "on")}, Rosapi = {(Rosapi ? "on" : "off")}");
        return true;
    }
}

namespace RosSharp.RosBridgeClient;

using System;
using System.Globalization;
using System.Security.Cryptography;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// One connection to a rosbridge server, speaking protocol v2: topics, services, ROS 2 actions,
/// status, fragments. Thread-safe: any thread may publish, subscribe or call at any time.
/// </summary>
/// <remarks>
/// One task reads the connection and one task writes it. Handlers (subscriptions, services,
/// actions, events) never run on the reading task: each consumer has its own ordered queue on the
/// thread pool, so a handler that blocks or throws delays only itself.
/// </remarks>
public sealed partial class RosSocket : IAsyncDisposable, IDisposable
{
    private readonly IProtocol protocol;
    private readonly ISerializer serializer;
    private readonly RosSocketOptions options;
    private readonly LogSink log;
    private readonly SerialQueue events;
    private readonly IncomingOperations incoming;
    private readonly OutgoingQueue<Outgoing> outgoing;
    private readonly OutgoingWriter writer;
    private readonly ConnectionAuthentication authentication;
    private readonly ConnectionSupervisor supervisor;
    private readonly bool pooledPublishes;
    private long nextId;

    // Part of every id this socket mints. The real ROS 2 bridge keeps one goal table for all
    // connections, so a counter alone would collide with another process's `…:1`; 64 random bits
    // keep ids apart across sockets and processes while the counter keeps them readable.
    private readonly string idToken = NewIdToken();
    private readonly Announcements announcements = new();

    /// <summary>
    /// A socket on <paramref name="protocol"/> with one of the built-in serializers, as ROS#'s
    /// <c>new RosSocket(new RosBridgeClient.Protocols.WebSocketNetProtocol(uri))</c>. It starts
    /// connecting at once; what is sent meanwhile waits for the connection.
    /// </summary>
    public RosSocket(IProtocol protocol, SerializerEnum serializer = SerializerEnum.Microsoft)
        : this(protocol, RosSocketOptions.Default with
        {
            Serializer = serializer == SerializerEnum.Newtonsoft_JSON ? NewtonsoftSerializer.Instance : MicrosoftSerializer.Instance,
        })
    {
    }

    /// <summary>A socket on <paramref name="protocol"/> that behaves as <paramref name="options"/> say.</summary>
    public RosSocket(IProtocol protocol, RosSocketOptions options)
    {
        this.protocol = protocol ?? throw new ArgumentNullException(nameof(protocol));
        this.options = options ?? throw new ArgumentNullException(nameof(options));
        serializer = options.Serializer ?? throw new ArgumentException("Options name no serializer.", nameof(options));
        if (options.FragmentSize is < 1)
        {
            throw new ArgumentException($"FragmentSize must be at least 1 character, not {options.FragmentSize}.", nameof(options));
        }

        if (options.MaxQueuedPublishBytes < 1)
        {
            throw new ArgumentException($"MaxQueuedPublishBytes must be at least 1 byte, not {options.MaxQueuedPublishBytes}.", nameof(options));
        }

        if (options.PublishWaitWhenFull < TimeSpan.Zero || options.PublishWaitWhenFull.TotalMilliseconds > int.MaxValue)
        {
            throw new ArgumentException($"PublishWaitWhenFull must be zero or longer, and finite, not {options.PublishWaitWhenFull}.", nameof(options));
        }

        if (options.KeepAlive is { Enabled: true } keepAlive && (keepAlive.Interval <= TimeSpan.Zero || keepAlive.Timeout <= TimeSpan.Zero))
        {
            throw new ArgumentException($"KeepAlive's Interval and Timeout must be longer than zero, not {keepAlive.Interval} and {keepAlive.Timeout}.", nameof(options));
        }

        outgoing = new OutgoingQueue<Outgoing>(options.MaxQueuedPublishBytes, dropped: item => item.Release());
        writer = new OutgoingWriter(protocol, serializer, options.FragmentSize, outgoing, announcements);
        // Only a transport that says it is done with the bytes once its send completes gets pooled
        // ones; any other might keep them, so it gets arrays of its own.
        pooledPublishes = serializer is MicrosoftSerializer or NewtonsoftSerializer && protocol is INonRetainingSender;
        log = new LogSink(options.Logger, options.Log, new RepeatLimiter(options.RepeatedWarningInterval));
        events = new SerialQueue(log, "RosSocket events");
        authentication = new ConnectionAuthentication(options.Authenticate, serializer);
        incoming = new IncomingOperations(options, serializer, log, protocol.Uri, topics, pendingCalls, services, sentGoals, actions, OnStatus);
        supervisor = new ConnectionSupervisor(protocol, options, log, outgoing, writer, authentication, new ConnectionHooks(
            stateChanged: state => events.Post(() => StateChanged?.Invoke(this, state)),
            lost: lost =>
            {
                FailPendingCalls(lost);
                EndSentGoals(lost.Cause);
                events.Post(() => ConnectionLost?.Invoke(this, lost));
            },
            ended: lost =>
            {
                FailPendingCalls(lost);
                EndSentGoals(lost.Cause);
            },
            received: incoming.ReceiveFrame,
            pingAsync: (timeout, token) => PingAsync(timeout, token)));
        (protocol as IBoundedReceiver)?.Limit(options.MaxMessageSize, text => log.WarnRepeated("Skipped an oversized message", text));
        if (options.AutoConnect)
        {
            Waits.Observe(ConnectAsync(CancellationToken.None));
        }
    }

    /// <summary>Raised when <see cref="State"/> changes; never on the receive loop.</summary>
    public event EventHandler<RosSocketState>? StateChanged;

    /// <summary>
    /// Raised when an open connection breaks and the socket starts reconnecting (see
    /// <see cref="RosSocketOptions.Reconnect"/>), after pending calls and goals sent from here have
    /// failed; never on the receive loop. A socket that closes instead completes <see cref="Completion"/>.
    /// </summary>
    public event EventHandler<RosConnectionException>? ConnectionLost;

    /// <summary>Raised for each <c>status</c> message from the bridge; never on the receive loop. Each is also logged.</summary>
    public event EventHandler<RosStatusMessage>? StatusReceived;

    /// <summary>The server's address.</summary>
    public Uri Uri => protocol.Uri;

    /// <summary>
    /// Counts the connections opened so far (0 before the first): what was queued under one number
    /// and finds another when it is written was caught by a break (see <c>PublishExempt</c>'s <c>wanted</c>).
    /// </summary>
    internal int ConnectionNumber => supervisor.ConnectionNumber;

    /// <summary>Where this socket, and the action clients and servers on it, write their log lines.</summary>
    internal LogSink LogSink => log;

    /// <summary>The serializer in use.</summary>
    public ISerializer Serializer => serializer;

    /// <summary>Where the connection stands.</summary>
    public RosSocketState State => supervisor.State;

    /// <summary>Why the socket closed, when it closed because of a failure.</summary>
    public Exception? CloseReason => supervisor.CloseReason;

    /// <summary>Completes when the socket has closed, for whatever reason.</summary>
    public Task Completion => supervisor.Completion;

    /// <summary>
    /// Opens the connection, or awaits the attempt already under way. Fails with a
    /// <see cref="RosConnectionException"/> naming the address and the cause.
    /// </summary>
    public Task ConnectAsync(CancellationToken cancellationToken = default) => supervisor.ConnectAsync(cancellationToken);

    /// <summary>Closes the connection after sending what is queued, as ROS#'s <c>Close</c> does; waits at most <paramref name="millisecondsWait"/> (at least 2 s) for the queue.</summary>
    public void Close(int millisecondsWait = 0)
    {
        TimeSpan grace = TimeSpan.FromMilliseconds(Math.Max(millisecondsWait, ConnectionSupervisor.CloseGrace.TotalMilliseconds));
        // Sync over async is safe here: nothing inside captures a context. It is ROS#'s blocking
        // Close; nothing in the async API calls it (DisposeAsync awaits CloseAsync).
        Task.Run(() => supervisor.CloseAsync(grace)).GetAwaiter().GetResult();
    }

    /// <summary>Sends what is queued, then closes the connection. Safe to call more than once.</summary>
    public Task CloseAsync(CancellationToken cancellationToken = default) => supervisor.CloseAsync(ConnectionSupervisor.CloseGrace, cancellationToken);

    /// <inheritdoc />
    public async ValueTask DisposeAsync()
    {
        await CloseAsync().ConfigureAwait(false);
        supervisor.Dispose();
    }

    /// <inheritdoc />
    public void Dispose() => Close();

    /// <summary>A <c>status</c> from the bridge: noted by the lifecycle (it may say why an <c>auth</c> was refused), then raised.</summary>
    private void OnStatus(RosStatusMessage status)
    {
        supervisor.NoteStatus(status);
        events.Post(() => StatusReceived?.Invoke(this, status));
    }

    /// <summary>A new id, <c>op:name:token:n</c>: unique across sockets and processes (see <see cref="idToken"/>).</summary>
    private static string NewIdToken()
    {
        byte[] bytes = new byte[8];
        RandomNumberGenerator.Fill(bytes);
        return BitConverter.ToUInt64(bytes, 0).ToString("x16", CultureInfo.InvariantCulture);
    }

    private string NextId(string op, string name) => $"{op}:{name}:{idToken}:{Interlocked.Increment(ref nextId)}";

    /// <summary>Queues an envelope for the writer; serialization errors surface here, at the caller.</summary>
    private Task Send<T>(T envelope, bool track)
    {
        byte[] bytes = serializer.Serialize(envelope);
        return SendRaw(bytes, track);
    }

    /// <summary>
    /// Queues an envelope that sets up something on the bridge (an advertisement, a subscription,
    /// an advertised service or action) and keeps it under <paramref name="key"/>, so a new
    /// connection sends it again before any other traffic.
    /// </summary>
    private void Announce<T>(string key, T envelope)
    {
        byte[] bytes = serializer.Serialize(envelope);
        announcements.Keep(key, bytes);
        _ = SendRaw(bytes, track: false);
    }

    /// <summary>Forgets what <see cref="Announce"/> kept under <paramref name="key"/>.</summary>
    private void Withdraw(string key) => announcements.Withdraw(key);

    /// <summary>Queues bytes that are no publish for the writer; they are exempt from <see cref="RosSocketOptions.MaxQueuedPublishBytes"/>.</summary>
    /// <param name="bytes">The envelope's JSON.</param>
    /// <param name="track">Whether the returned task completes when the bytes are written, rather than at once.</param>
    /// <param name="wanted">
    /// Asked just before the bytes are written: a call or goal that already failed, because the
    /// connection broke before it went out, must not reach the next connection as a stray.
    /// </param>
    private Task SendRaw(byte[] bytes, bool track, Func<bool>? wanted = null)
    {
        TaskCompletionSource<bool>? sent = track ? new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously) : null;
        if (!outgoing.TryAdd(new Outgoing(bytes, sent, wanted)))
        {
            throw Closed();
        }

        return sent?.Task ?? Task.CompletedTask;
    }

    /// <summary>Why nothing more can be sent: the socket is closed.</summary>
    private RosConnectionException Closed() => supervisor.ClosedError();

    /// <summary>Asks the bridge to send only <c>status</c> messages of <paramref name="level"/> and above.</summary>
    /// <param name="level"><c>info</c>, <c>warning</c>, <c>error</c> or <c>none</c>.</param>
    public void SetLevel(string level)
    {
        if (level is not ("info" or "warning" or "error" or "none"))
        {
            throw new ArgumentException($"The level is info, warning, error or none, not '{level}'.", nameof(level));
        }

        _ = Send(new SetLevel { id = NextId("set_level", level), level = level }, track: false);
    }

    /// <summary>
    /// Sends a rosauth <c>auth</c> operation; it must be the first message on the connection, so
    /// create the socket with <see cref="RosSocketOptions.AutoConnect"/> and call this before anything else.
    /// After a reconnect the socket sends the same <c>auth</c> again, first; a bridge accepts a copy
    /// only briefly (rosauth) or never (this project's bridge); one it refuses closes the socket. A
    /// socket that reconnects should make a fresh one per connection with <see cref="RosSocketOptions.Authenticate"/>.
    /// </summary>
    public Task AuthenticateAsync(Authentication authentication)
    {
        if (authentication is null)
        {
            throw new ArgumentNullException(nameof(authentication));
        }

        // Kept first, so a connection that opens meanwhile sends this one; then it is not sent again there.
        byte[] bytes = serializer.Serialize(authentication);
        this.authentication.Remember(authentication);
        return SendRaw(bytes, track: true, wanted: () => !this.authentication.WrittenFirstOn(ConnectionNumber));
    }
}

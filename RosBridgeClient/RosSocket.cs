namespace RosSharp.RosBridgeClient;

using System;
using System.Globalization;
using System.Security.Cryptography;
using System.Threading;
using System.Threading.Tasks;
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
    private static readonly TimeSpan CloseGrace = TimeSpan.FromSeconds(2);

    private readonly IProtocol protocol;
    private readonly ISerializer serializer;
    private readonly RosSocketOptions options;
    private readonly LogSink log;
    private readonly SerialQueue events;
    private readonly IncomingOperations incoming;
    private readonly OutgoingQueue<Outgoing> outgoing;
    private readonly OutgoingWriter writer;
    private readonly bool pooledPublishes;
    private readonly CancellationTokenSource lifetime = new();
    private readonly object stateLock = new();
    private readonly TaskCompletionSource<bool> closed = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private long nextId;

    // Part of every id this socket mints. The real ROS 2 bridge keeps one goal table for all
    // connections, so a counter alone would collide with another process's `…:1`; 64 random bits
    // keep ids apart across sockets and processes while the counter keeps them readable.
    private readonly string idToken = NewIdToken();
    private RosSocketState state = RosSocketState.Disconnected;
    private readonly Announcements announcements = new();
    private readonly Random jitter = new();
    private Task? connecting;
    private SocketConnection? current;
    private Task? reconnecting;
    private Exception? closeReason;
    private int connectionNumber;
    private volatile bool closeRequested;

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
        // Only a built-in transport is known to be done with the bytes once its send completes;
        // a user's own might keep them, so it gets arrays of its own.
        pooledPublishes = serializer is MicrosoftSerializer or NewtonsoftSerializer && protocol is WebSocketNetProtocol or WebSocketSharpProtocol;
        log = new LogSink(options.Logger, options.Log, new RepeatLimiter(options.RepeatedWarningInterval));
        events = new SerialQueue(log, "RosSocket events");
        incoming = new IncomingOperations(options, serializer, log, protocol.Uri, topics, pendingCalls, services, sentGoals, actions, status => events.Post(() => StatusReceived?.Invoke(this, status)));
        (protocol as IBoundedReceiver)?.Limit(options.MaxMessageSize, text => log.WarnRepeated("Skipped an oversized message", text));
        if (options.AutoConnect)
        {
            Observe(ConnectAsync(CancellationToken.None));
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
    internal int ConnectionNumber => Volatile.Read(ref connectionNumber);

    /// <summary>Where this socket, and the action clients and servers on it, write their log lines.</summary>
    internal LogSink LogSink => log;

    /// <summary>The serializer in use.</summary>
    public ISerializer Serializer => serializer;

    /// <summary>Where the connection stands.</summary>
    public RosSocketState State
    {
        get
        {
            lock (stateLock)
            {
                return state;
            }
        }
    }

    /// <summary>Why the socket closed, when it closed because of a failure.</summary>
    public Exception? CloseReason
    {
        get
        {
            lock (stateLock)
            {
                return closeReason;
            }
        }
    }

    /// <summary>Completes when the socket has closed, for whatever reason.</summary>
    public Task Completion => closed.Task;

    /// <summary>
    /// Opens the connection, or awaits the attempt already under way. Fails with a
    /// <see cref="RosConnectionException"/> naming the address and the cause.
    /// </summary>
    public Task ConnectAsync(CancellationToken cancellationToken = default)
    {
        Task attempt;
        lock (stateLock)
        {
            // A closed socket never opens again: only an attempt that is failing, or has failed,
            // is worth awaiting, for its own reason; a connection that was made and closed is not.
            if (state == RosSocketState.Closed && connecting is not { Status: not TaskStatus.RanToCompletion })
            {
                return Task.FromException(new RosConnectionException(Uri, CloseReason?.Message.TrimEnd('.') ?? "the socket is closed"));
            }

            connecting ??= ConnectCoreAsync();
            attempt = connecting;
        }

        return cancellationToken.CanBeCanceled ? WaitAsync(attempt, cancellationToken) : attempt;
    }

    /// <summary>Closes the connection after sending what is queued, as ROS#'s <c>Close</c> does; waits at most <paramref name="millisecondsWait"/> (at least 2 s) for the queue.</summary>
    public void Close(int millisecondsWait = 0)
    {
        TimeSpan grace = TimeSpan.FromMilliseconds(Math.Max(millisecondsWait, CloseGrace.TotalMilliseconds));
        // Sync over async is safe here: nothing inside captures a context.
        Task.Run(() => CloseAsync(grace)).GetAwaiter().GetResult();
    }

    /// <summary>Sends what is queued, then closes the connection. Safe to call more than once.</summary>
    public Task CloseAsync(CancellationToken cancellationToken = default) => CloseAsync(CloseGrace, cancellationToken);

    /// <inheritdoc />
    public async ValueTask DisposeAsync()
    {
        await CloseAsync().ConfigureAwait(false);
        lifetime.Dispose();
    }

    /// <inheritdoc />
    public void Dispose() => Close();

    private static Task WaitAsync(Task task, CancellationToken cancellationToken) => Waits.WaitAsync(task, cancellationToken);

    /// <summary>Marks a task nobody awaits as observed, so its failure is not an unobserved exception.</summary>
    private static void Observe(Task task) => _ = task.ContinueWith(
        t => _ = t.Exception,
        CancellationToken.None,
        TaskContinuationOptions.OnlyOnFaulted | TaskContinuationOptions.ExecuteSynchronously,
        TaskScheduler.Default);

    private async Task ConnectCoreAsync()
    {
        SetState(RosSocketState.Connecting);
        using var timeout = CancellationTokenSource.CreateLinkedTokenSource(lifetime.Token);
        timeout.CancelAfter(options.ConnectTimeout);
        try
        {
            await protocol.ConnectAsync(timeout.Token).ConfigureAwait(false);
        }
        catch (Exception e)
        {
            RosConnectionException failure = e switch
            {
                RosConnectionException known => known,
                OperationCanceledException when lifetime.IsCancellationRequested => new RosConnectionException(Uri, "the socket was closed while connecting", e),
                OperationCanceledException => new RosConnectionException(Uri, $"timed out after {options.ConnectTimeout.TotalSeconds:0.###} s", e),
                _ => new RosConnectionException(Uri, RosConnectionException.Describe(e), e),
            };
            log.Error(failure.Message);
            Shutdown(failure);
            throw failure;
        }

        if (!SetState(RosSocketState.Connected))
        {
            // Closed while the transport was connecting: the connection must not come to life.
            var late = new RosConnectionException(Uri, "the socket was closed while connecting");
            await protocol.DisposeAsync().ConfigureAwait(false);
            throw late;
        }

        log.Info($"Connected to {Uri}.");
        StartConnection(restore: false);
    }

    private void StartConnection(bool restore)
    {
        var connection = new SocketConnection(lifetime.Token, restore);
        lock (stateLock)
        {
            current = connection;
        }

        Interlocked.Increment(ref connectionNumber);

        connection.Reader = Task.Run(() => ReadLoopAsync(connection));
        connection.Writer = Task.Run(() => WriteLoopAsync(connection));
        if (options.KeepAlive is { Enabled: true } keepAlive)
        {
            _ = Task.Run(() => KeepAliveWatch.RunAsync(
                connection,
                keepAlive,
                probe: (timeout, token) => Observe(PingAsync(timeout, token)),
                silentTooLong: silent =>
                {
                    var lost = new RosConnectionException(Uri, $"the server was silent for {silent.TotalSeconds:0.0##} s and did not answer a probe");
                    log.Warn($"{Uri} sent nothing for {silent.TotalSeconds:0.0##} s; the connection is lost.");
                    OnConnectionBroken(connection, lost);
                }));
        }

        connection.Started.TrySetResult(true);
    }

    /// <summary>
    /// An open connection broke: closes the socket, or, with reconnect on, fails what was in
    /// flight and starts reconnecting. Runs once per connection, on its reader or writer.
    /// </summary>
    private void OnConnectionBroken(SocketConnection connection, RosConnectionException lost)
    {
        if (Interlocked.Exchange(ref connection.Broken, 1) != 0)
        {
            return;
        }

        if (!options.Reconnect.Enabled || closeRequested)
        {
            Shutdown(lost);
            return;
        }

        connection.Stop();
        if (!SetState(RosSocketState.Reconnecting))
        {
            return;
        }

        log.Warn($"Lost the connection to {Uri} ({lost.Cause}); reconnecting.");
        FailPendingCalls(lost);
        EndSentGoals(lost.Cause);
        events.Post(() => ConnectionLost?.Invoke(this, lost));
        lock (stateLock)
        {
            reconnecting = Task.Run(() => ReconnectAsync(connection, lost));
        }
    }

    private async Task ReconnectAsync(SocketConnection broken, RosConnectionException lost)
    {
        // The transport serves one connection at a time: the old one's loops must be done with it.
        await broken.Started.Task.ConfigureAwait(false);
        await Task.WhenAll(broken.Reader, broken.Writer).ConfigureAwait(false);
        broken.Dispose();
        ReconnectOptions policy = options.Reconnect;
        string cause = lost.Cause;
        int attempt = 0;
        while (policy.MaxAttempts is not { } most || attempt < most)
        {
            attempt++;
            try
            {
                await Task.Delay(policy.DelayBefore(attempt, jitter.NextDouble()), lifetime.Token).ConfigureAwait(false);
                using var timeout = CancellationTokenSource.CreateLinkedTokenSource(lifetime.Token);
                timeout.CancelAfter(options.ConnectTimeout);
                await protocol.ConnectAsync(timeout.Token).ConfigureAwait(false);
            }
            catch (OperationCanceledException) when (lifetime.IsCancellationRequested)
            {
                return;
            }
#pragma warning disable CA1031 // Any failure to connect is one more attempt.
            catch (Exception e)
#pragma warning restore CA1031
            {
                cause = e is RosConnectionException known ? known.Cause : e is OperationCanceledException ? "timed out" : RosConnectionException.Describe(e);
                log.Info($"Reconnect attempt {attempt} to {Uri} failed: {cause}.");
                continue;
            }

            if (closeRequested || State != RosSocketState.Reconnecting)
            {
                return;
            }

            StartConnection(restore: true);
            if (SetState(RosSocketState.Connected))
            {
                log.Info($"Reconnected to {Uri} after {attempt} attempt(s).");
            }

            return;
        }

        log.Error($"Gave up reconnecting to {Uri} after {attempt} attempt(s).");
        Shutdown(new RosConnectionException(Uri, $"gave up reconnecting after {attempt} attempt(s): {cause}"));
    }

    private async Task CloseAsync(TimeSpan grace, CancellationToken cancellationToken = default)
    {
        Task? running;
        Task? receiving;
        lock (stateLock)
        {
            bool open = state != RosSocketState.Closed;
            running = open ? current?.Writer : null;
            receiving = open ? current?.Reader : null;
        }

        // From here on, the end of the stream is the close we asked for, not a lost connection.
        closeRequested = true;
        if (running is not null)
        {
            // Let the writer send what was queued before the close, then stop it.
            outgoing.Complete();
            using var wait = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken);
            wait.CancelAfter(grace);
            try
            {
                await WaitAsync(running, wait.Token).ConfigureAwait(false);
            }
            catch (OperationCanceledException)
            {
                log.Warn("Closing before every queued message was sent.");
            }

            try
            {
                await protocol.CloseAsync(wait.Token).ConfigureAwait(false);
            }
#pragma warning disable CA1031 // The connection is going away; a failed goodbye changes nothing.
            catch (Exception e)
#pragma warning restore CA1031
            {
                log.Debug("Close handshake failed: " + e.Message);
            }

            // The server answers our close frame with its own once it has read everything before
            // it, and the stream then ends. Tearing the connection down sooner can reset it and
            // lose the last messages still in flight, so wait for that end, within the grace.
            if (receiving is not null)
            {
                try
                {
                    await WaitAsync(receiving, wait.Token).ConfigureAwait(false);
                }
                catch (OperationCanceledException)
                {
                    log.Debug("The server did not finish the close handshake in time.");
                }
            }
        }

        Shutdown(null);
        Task? retrying;
        lock (stateLock)
        {
            retrying = reconnecting;
        }

        // A reconnect under way stops at the lifetime's end; the transport must be free of it first.
        if (retrying is not null)
        {
            await retrying.ConfigureAwait(false);
        }

        SocketConnection? last;
        lock (stateLock)
        {
            last = current;
        }

        await protocol.DisposeAsync().ConfigureAwait(false);
        if (last is not null)
        {
            await last.Started.Task.ConfigureAwait(false);
            await last.Reader.ConfigureAwait(false);
        }

        // The receive loop may have counted more while the close was under way.
        log.FlushRepeated();
    }

    /// <summary>Ends everything that waits on this connection, once: calls fail, goals end, queued messages fail.</summary>
    private void Shutdown(Exception? reason)
    {
        lock (stateLock)
        {
            if (state == RosSocketState.Closed)
            {
                return;
            }

            closeReason = reason;
        }

        SetState(RosSocketState.Closed);
        lifetime.Cancel();
        outgoing.Complete();
        var lost = reason as RosConnectionException ?? new RosConnectionException(Uri, reason?.Message.TrimEnd('.') ?? "the socket was closed", reason);
        while (outgoing.TryTake(out Outgoing item))
        {
            item.Release();
            item.Sent?.TrySetException(lost);
        }

        FailPendingCalls(lost);
        EndSentGoals(lost.Cause);
        closed.TrySetResult(true);
        log.FlushRepeated();
        if (reason is null)
        {
            log.Info($"Closed the connection to {Uri}.");
        }
    }

    /// <summary>Moves to <paramref name="next"/>; nothing leaves <see cref="RosSocketState.Closed"/>.</summary>
    /// <returns>Whether the state is now <paramref name="next"/>.</returns>
    private bool SetState(RosSocketState next)
    {
        lock (stateLock)
        {
            if (state == next)
            {
                return true;
            }

            if (state == RosSocketState.Closed)
            {
                return false;
            }

            state = next;
        }

        events.Post(() => StateChanged?.Invoke(this, next));
        return true;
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
    private RosConnectionException Closed() => new(Uri, CloseReason?.Message.TrimEnd('.') ?? "the socket is closed");

    private async Task WriteLoopAsync(SocketConnection connection)
    {
        await connection.Started.Task.ConfigureAwait(false);
        try
        {
            await writer.RunAsync(connection.Restore, connection.Token).ConfigureAwait(false);
        }
        catch (OperationCanceledException)
        {
            // Closing, or the connection broke and its reader saw it first.
        }
#pragma warning disable CA1031 // Any transport failure ends the connection the same way.
        catch (Exception e)
#pragma warning restore CA1031
        {
            log.Error($"Sending to {Uri} failed; the connection is lost.", e);
            OnConnectionBroken(connection, e as RosConnectionException ?? new RosConnectionException(Uri, "sending failed: " + e.Message, e));
        }
    }

    private async Task ReadLoopAsync(SocketConnection connection)
    {
        await connection.Started.Task.ConfigureAwait(false);
        CancellationToken token = connection.Token;
        try
        {
            while (!token.IsCancellationRequested)
            {
                byte[]? message = await protocol.ReceiveAsync(token).ConfigureAwait(false);
                if (message is null)
                {
                    // The server's answer to our own close handshake also ends the stream.
                    if (State != RosSocketState.Closed && !token.IsCancellationRequested && !closeRequested)
                    {
                        log.Warn($"The connection to {Uri} was closed by the server.");
                        OnConnectionBroken(connection, new RosConnectionException(Uri, "the connection was lost"));
                        await AnswerServerCloseAsync(connection).ConfigureAwait(false);
                    }

                    return;
                }

                connection.Received();
                incoming.ReceiveFrame(message);
            }
        }
        catch (OperationCanceledException)
        {
            // Closing.
        }
#pragma warning disable CA1031 // A transport failure ends the connection; it must not go unobserved.
        catch (Exception e)
#pragma warning restore CA1031
        {
            if (closeRequested)
            {
                log.Debug($"Receiving ended while closing: {e.Message}");
                return;
            }

            // A transport's own RosConnectionException already says why in words; keep it as the reason.
            RosConnectionException reason = e as RosConnectionException ?? new RosConnectionException(Uri, "the connection was lost: " + e.Message, e);
            log.Error($"Receiving from {Uri} failed; the connection is lost: {reason.Cause}.", e);
            OnConnectionBroken(connection, reason);
        }
    }

    /// <summary>Completes the close handshake the server began, so it need not wait out its own timeout.</summary>
    private async Task AnswerServerCloseAsync(SocketConnection connection)
    {
        // The writer stops when the connection breaks; only then may the close frame be sent.
        await connection.Writer.ConfigureAwait(false);
        using var wait = new CancellationTokenSource(CloseGrace);
        try
        {
            await protocol.CloseAsync(wait.Token).ConfigureAwait(false);
        }
#pragma warning disable CA1031 // The server is gone either way.
        catch (Exception e)
#pragma warning restore CA1031
        {
            log.Debug("Answering the server's close failed: " + e.Message);
        }
    }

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
    /// </summary>
    public Task AuthenticateAsync(Authentication authentication)
    {
        if (authentication is null)
        {
            throw new ArgumentNullException(nameof(authentication));
        }

        return Send(authentication, track: true);
    }
}

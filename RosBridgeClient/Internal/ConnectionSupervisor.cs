namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Protocols;

/// <summary>
/// A socket's connection lifecycle and the state that says where it stands: connect, run, break,
/// back off, reconnect (the writer then replays the announcements, after the <c>auth</c>), close,
/// and the shutdown that ends everything still waiting. Nothing leaves <see cref="RosSocketState.Closed"/>.
/// </summary>
internal sealed class ConnectionSupervisor : IDisposable
{
    /// <summary>How long a close waits, at least, for the queue to drain and the server to answer.</summary>
    public static readonly TimeSpan CloseGrace = TimeSpan.FromSeconds(2);

    /// <summary>
    /// How long a reconnect waits, at most, for the lost connection's loops: its reader answers the
    /// server's close within two graces (the writer's end, then the close frame), plus a margin.
    /// </summary>
    private static readonly TimeSpan LoopsEndBound = CloseGrace * 3;

    private readonly IProtocol protocol;
    private readonly RosSocketOptions options;
    private readonly LogSink log;
    private readonly OutgoingQueue<Outgoing> outgoing;
    private readonly ConnectionHooks hooks;
    private readonly ConnectionRunner runner;
    private readonly CancellationTokenSource lifetime = new();
    private readonly TaskCompletionSource<bool> closed = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private readonly Random jitter = new();

    // The one lock. It guards the state machine's moves (state, with closeReason set on the move
    // to Closed) and the start of the one connect attempt (connecting): each is a check and a
    // write that must be one step, as two threads may race to it (a break on the reader against
    // one on the writer, a refused auth or a failed connect against the user's close, two
    // ConnectAsync calls). A lock rather than an owner loop because every caller needs the
    // result at once and synchronously: RosSocket.State is a property, a move decides on the
    // caller's thread whether it goes on reconnecting, and Shutdown must have ended everything
    // waiting before it returns. Held only for those few reads and writes: the hooks, the log
    // and the connect itself run outside it.
    private readonly object transitions = new();
    private volatile RosSocketState state = RosSocketState.Disconnected;
    private volatile Exception? closeReason;
    private Task? connecting;

    // Each published whole by the one task at a time that starts a connection or a reconnect,
    // read once by others (a status, the close), with no invariant between them: volatile
    // suffices.
    private volatile SocketConnection? current;
    private volatile Task? reconnecting;

    private int connectionNumber;
    private volatile bool closeRequested;

    public ConnectionSupervisor(IProtocol protocol, RosSocketOptions options, LogSink log, OutgoingQueue<Outgoing> outgoing, OutgoingWriter writer, ConnectionAuthentication authentication, ConnectionHooks hooks)
    {
        this.protocol = protocol;
        this.options = options;
        this.log = log;
        this.outgoing = outgoing;
        this.hooks = hooks;
        Lifetime = lifetime.Token;
        runner = new ConnectionRunner(
            protocol,
            writer,
            options,
            log,
            hooks,
            authentication,
            closing: () => closeRequested || State == RosSocketState.Closed,
            broken: OnConnectionBroken,
            refused: Shutdown);
    }

    /// <summary>Canceled when the socket closes; still readable after <see cref="Dispose"/>.</summary>
    public CancellationToken Lifetime { get; }

    /// <summary>Counts the connections opened so far (0 before the first).</summary>
    public int ConnectionNumber => Volatile.Read(ref connectionNumber);

    public RosSocketState State => state;

    // Written before the move to Closed publishes it, so whoever sees Closed sees the reason.
    public Exception? CloseReason => closeReason;

    public Task Completion => closed.Task;

    private Uri Uri => protocol.Uri;

    /// <summary>Opens the connection, or awaits the attempt already under way.</summary>
    public Task ConnectAsync(CancellationToken cancellationToken)
    {
        Task attempt;
        Task<Task>? starting = null;
        lock (transitions)
        {
            // A closed socket never opens again: only an attempt that is failing, or has failed,
            // is worth awaiting, for its own reason; a connection that was made and closed is not.
            if (state == RosSocketState.Closed && connecting is not { Status: not TaskStatus.RanToCompletion })
            {
                return Task.FromException(ClosedError());
            }

            if (connecting is null)
            {
                starting = new Task<Task>(ConnectCoreAsync);
                connecting = starting.Unwrap();
            }

            attempt = connecting;
        }

        // Started here, on the caller's thread as before, but outside the lock: its first step
        // tells the move to Connecting, and the hooks are told under no lock.
        starting?.RunSynchronously(TaskScheduler.Default);
        return cancellationToken.CanBeCanceled ? Waits.WaitAsync(attempt, cancellationToken) : attempt;
    }

    /// <summary>Why nothing more can be sent: the socket is closed.</summary>
    public RosConnectionException ClosedError() => new(Uri, CloseReason?.Message.TrimEnd('.') ?? "the socket is closed");

    /// <summary>Notes a <c>status</c> from the bridge: an error while an <c>auth</c> awaits its answer says why it was refused.</summary>
    public void NoteStatus(RosStatusMessage status)
    {
        SocketConnection? connection = current;
        if (connection is { AwaitingAuthentication: true } && status.Level == "error")
        {
            connection.RefusalText = status.Text;
        }
    }

    /// <summary>Sends what is queued, within <paramref name="grace"/>, then closes the connection and ends everything waiting on it.</summary>
    public async Task CloseAsync(TimeSpan grace, CancellationToken cancellationToken = default)
    {
        SocketConnection? open = state != RosSocketState.Closed ? current : null;
        Task? running = open?.Writer;
        Task? receiving = open?.Reader;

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
                await Waits.WaitAsync(running, wait.Token).ConfigureAwait(false);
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
                    await Waits.WaitAsync(receiving, wait.Token).ConfigureAwait(false);
                }
                catch (OperationCanceledException)
                {
                    log.Debug("The server did not finish the close handshake in time.");
                }
            }
        }

        Shutdown(null);
        Task? retrying = reconnecting;

        // A reconnect under way stops at the lifetime's end; the transport must be free of it first.
        if (retrying is not null)
        {
            await WithinGraceAsync(retrying, grace, "The reconnect under way did not stop").ConfigureAwait(false);
        }

        SocketConnection? last = current;

        await WithinGraceAsync(protocol.DisposeAsync().AsTask(), grace, "The transport did not finish closing").ConfigureAwait(false);
        if (last is not null)
        {
            await WithinGraceAsync(LoopsEndedAsync(last, readerOnly: true), grace, "The receive loop did not end").ConfigureAwait(false);
        }

        // The receive loop may have counted more while the close was under way.
        log.FlushRepeated();
    }

    /// <inheritdoc />
    public void Dispose() => lifetime.Dispose();

    /// <summary>Awaits <paramref name="connection"/>'s loops: its reader, and its writer unless <paramref name="readerOnly"/>.</summary>
    private static async Task LoopsEndedAsync(SocketConnection connection, bool readerOnly)
    {
        await connection.Started.Task.ConfigureAwait(false);
        await (readerOnly ? connection.Reader : Task.WhenAll(connection.Reader, connection.Writer)).ConfigureAwait(false);
    }

    private async Task ConnectCoreAsync()
    {
        SetState(RosSocketState.Connecting);
        try
        {
            await ConnectTransportAsync().ConfigureAwait(false);
        }
        catch (Exception e)
        {
            RosConnectionException failure = e switch
            {
                RosConnectionException known => known,
                OperationCanceledException when Lifetime.IsCancellationRequested => new RosConnectionException(Uri, "the socket was closed while connecting", e),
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

    /// <summary>
    /// One connect of the transport within <see cref="RosSocketOptions.ConnectTimeout"/>, ended by
    /// the close too; a transport that does not heed the token is given up on all the same.
    /// </summary>
    /// <exception cref="OperationCanceledException">Timed out, or the socket closed.</exception>
    private async Task ConnectTransportAsync()
    {
        using var timeout = CancellationTokenSource.CreateLinkedTokenSource(Lifetime);
        timeout.CancelAfter(options.ConnectTimeout);
        Task connect = protocol.ConnectAsync(timeout.Token);
        try
        {
            await Waits.WaitAsync(connect, timeout.Token).ConfigureAwait(false);
        }
        catch (OperationCanceledException) when (!connect.IsCompleted)
        {
            Waits.Observe(connect);
            throw;
        }
    }

    private void StartConnection(bool restore)
    {
        var connection = new SocketConnection(Lifetime, restore, Interlocked.Increment(ref connectionNumber));
        current = connection;
        runner.Run(connection);
    }

    /// <summary>
    /// An open connection broke: closes the socket, or, with reconnect on, fails what was in
    /// flight and starts reconnecting. Runs once per connection, on its reader or writer.
    /// </summary>
    /// <param name="connection">The connection that broke.</param>
    /// <param name="lost">Why.</param>
    /// <param name="closedByServer">Whether the server ended it, rather than a failure of the transport.</param>
    private void OnConnectionBroken(SocketConnection connection, RosConnectionException lost, bool closedByServer)
    {
        if (!connection.TryMarkBroken())
        {
            return;
        }

        if (closedByServer && RefusedAuthentication(connection) is { } refusal)
        {
            // Another connection would be refused the same way: close, saying why.
            log.Error($"{Uri} refused the authentication; the socket closes.");
            Shutdown(refusal);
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
        hooks.Lost(lost);
        reconnecting = Task.Run(() => ReconnectAsync(connection, lost));
    }

    /// <summary>
    /// Whether the server's end of <paramref name="connection"/> was its refusal of the
    /// <c>auth</c>: it came before the answer to what followed the <c>auth</c>, and the bridge
    /// closed with 1008 (policy violation: this project's bridge, which says why in an error
    /// <c>status</c> first and in the close's reason) or without a status (rosbridge's ROS 1 handlers,
    /// which ClientWebSocket reports as 1000 with no reason). A close that says the server is done
    /// with a reason, going away, restarting or full (1000 with a reason, 1001, 1012, 1013), or a
    /// reset (1006), is a lost connection like any other. With a user's transport, which does not tell, any close is.
    /// </summary>
    /// <returns>The error to close the socket with, or <c>null</c>.</returns>
    private RosConnectionException? RefusedAuthentication(SocketConnection connection)
    {
        var report = protocol as IServerCloseReport;
        int? status = report?.LastCloseStatus;
        // ClientWebSocket reads a close frame that carries no status as 1000 with no reason, which
        // is exactly how rosbridge's ROS 1 server closes at a refused auth; a server that closes
        // politely for another reason says why (or says 1001, 1012, 1013).
        bool statusless = status is null or 1005 || (status == 1000 && string.IsNullOrEmpty(report?.LastCloseReason));
        if (!connection.AwaitingAuthentication || !(statusless || status == 1008))
        {
            return null;
        }

        string why = (connection.RefusalText ?? report?.LastCloseReason) is { } text
            ? text.TrimEnd('.')
            : "it closed the connection before answering what followed the auth" + (status is { } code ? $" (close status {code})" : "");
        return new RosConnectionException(Uri, "the bridge refused the authentication: " + why);
    }

    private async Task ReconnectAsync(SocketConnection broken, RosConnectionException lost)
    {
        // The transport serves one connection at a time: the old one's loops must be done with it.
        // They end within the grace of answering the server's close; a loop stuck in a call the
        // transport cannot interrupt must not silence the reconnect, so past that it goes on, saying so.
        Task ended = LoopsEndedAsync(broken, readerOnly: false);
        using (var bound = CancellationTokenSource.CreateLinkedTokenSource(Lifetime))
        {
            bound.CancelAfter(LoopsEndBound);
            try
            {
                await Waits.WaitAsync(ended, bound.Token).ConfigureAwait(false);
            }
            catch (OperationCanceledException) when (Lifetime.IsCancellationRequested)
            {
                return;
            }
            catch (OperationCanceledException)
            {
                Waits.Observe(ended);
                log.Warn($"The lost connection to {Uri} did not stop within {LoopsEndBound.TotalSeconds:0.###} s; reconnecting without waiting for it.");
            }
        }

        if (ended.IsCompleted)
        {
            // A loop still running may yet look at its token; its source is then left to the collector.
            broken.Dispose();
        }

        ReconnectOptions policy = options.Reconnect;
        string cause = lost.Cause;
        int attempt = 0;
        while (policy.MaxAttempts is not { } most || attempt < most)
        {
            attempt++;
            try
            {
                await Task.Delay(policy.DelayBefore(attempt, jitter.NextDouble()), Lifetime).ConfigureAwait(false);
                await ConnectTransportAsync().ConfigureAwait(false);
            }
            catch (OperationCanceledException) when (Lifetime.IsCancellationRequested)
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

    /// <summary>Awaits <paramref name="task"/> for at most <paramref name="grace"/>; past it, says so and goes on.</summary>
    private async Task WithinGraceAsync(Task task, TimeSpan grace, string what)
    {
        using var wait = new CancellationTokenSource(grace);
        try
        {
            await Waits.WaitAsync(task, wait.Token).ConfigureAwait(false);
        }
        catch (OperationCanceledException) when (wait.IsCancellationRequested)
        {
            Waits.Observe(task);
            log.Warn($"{what} within {grace.TotalSeconds:0.###} s of the close; the socket closed without it.");
        }
    }

    /// <summary>Ends everything that waits on this connection, once: calls fail, goals end, queued messages fail.</summary>
    private void Shutdown(Exception? reason)
    {
        if (!MoveTo(RosSocketState.Closed, reason, out bool moved) || !moved)
        {
            return;
        }

        lifetime.Cancel();
        outgoing.Complete();
        var lost = reason as RosConnectionException ?? new RosConnectionException(Uri, reason?.Message.TrimEnd('.') ?? "the socket was closed", reason);
        while (outgoing.TryTake(out Outgoing item))
        {
            item.Release();
            item.Sent?.TrySetException(lost);
        }

        hooks.Ended(lost);
        closed.TrySetResult(true);
        log.FlushRepeated();
        if (reason is null)
        {
            log.Info($"Closed the connection to {Uri}.");
        }
    }

    /// <summary>Moves to <paramref name="next"/>; nothing leaves <see cref="RosSocketState.Closed"/>.</summary>
    /// <returns>Whether the state is now <paramref name="next"/>.</returns>
    private bool SetState(RosSocketState next) => MoveTo(next, null, out _);

    /// <summary>
    /// Moves to <paramref name="next"/>, with <paramref name="reason"/> when that is
    /// <see cref="RosSocketState.Closed"/>; nothing leaves Closed. The move is one step, so of
    /// two racing to close only one goes on to end everything, with its own reason.
    /// </summary>
    /// <returns>Whether the state is now <paramref name="next"/>; <paramref name="moved"/> says whether this call moved it.</returns>
    private bool MoveTo(RosSocketState next, Exception? reason, out bool moved)
    {
        moved = false;
        lock (transitions)
        {
            if (state == next)
            {
                return true;
            }

            if (state == RosSocketState.Closed)
            {
                return false;
            }

            if (next == RosSocketState.Closed)
            {
                closeReason = reason;
            }

            state = next;
            moved = true;
        }

        hooks.StateChanged(next);
        return true;
    }
}

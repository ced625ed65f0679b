namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Protocols;

/// <summary>
/// Runs one open connection: its reader, its writer (the <c>auth</c> first, then the outgoing
/// writer), and its keep-alive watch; reports, once per connection, how it broke.
/// </summary>
internal sealed class ConnectionRunner
{
    private readonly IProtocol protocol;
    private readonly OutgoingWriter writer;
    private readonly RosSocketOptions options;
    private readonly LogSink log;
    private readonly ConnectionHooks hooks;
    private readonly ConnectionAuthentication authentication;
    private readonly Func<bool> closing;
    private readonly Action<SocketConnection, RosConnectionException, bool> broken;
    private readonly Action<RosConnectionException> refused;

    /// <param name="protocol">The transport, which serves one connection at a time.</param>
    /// <param name="writer">The one writer of the outgoing queue.</param>
    /// <param name="options">The socket's options (keep-alive, connect timeout).</param>
    /// <param name="log">The socket's log.</param>
    /// <param name="hooks">The socket's side: received frames, pings.</param>
    /// <param name="authentication">What to write first on each connection.</param>
    /// <param name="closing">Whether the user asked to close: an end of stream is then that close, not a break.</param>
    /// <param name="broken">Told that a connection broke, why, and whether the server ended it cleanly.</param>
    /// <param name="refused">Told that the socket cannot go on: its authentication could not be made.</param>
    public ConnectionRunner(
        IProtocol protocol,
        OutgoingWriter writer,
        RosSocketOptions options,
        LogSink log,
        ConnectionHooks hooks,
        ConnectionAuthentication authentication,
        Func<bool> closing,
        Action<SocketConnection, RosConnectionException, bool> broken,
        Action<RosConnectionException> refused)
    {
        this.protocol = protocol;
        this.writer = writer;
        this.options = options;
        this.log = log;
        this.hooks = hooks;
        this.authentication = authentication;
        this.closing = closing;
        this.broken = broken;
        this.refused = refused;
    }

    private Uri Uri => protocol.Uri;

    /// <summary>Starts the loops of <paramref name="connection"/>; each waits for <see cref="SocketConnection.Started"/>, which this sets last.</summary>
    public void Run(SocketConnection connection)
    {
        connection.Reader = Task.Run(() => ReadLoopAsync(connection));
        connection.Writer = Task.Run(() => WriteLoopAsync(connection));
        if (options.KeepAlive is { Enabled: true } keepAlive)
        {
            _ = Task.Run(() => KeepAliveWatch.RunAsync(
                connection,
                keepAlive,
                probe: (timeout, token) => Waits.Observe(hooks.PingAsync(timeout, token)),
                silentTooLong: silent =>
                {
                    var lost = new RosConnectionException(Uri, $"the server was silent for {silent.TotalSeconds:0.0##} s and did not answer a probe");
                    log.Warn($"{Uri} sent nothing for {silent.TotalSeconds:0.0##} s; the connection is lost.");
                    broken(connection, lost, false);
                }));
        }

        connection.Started.TrySetResult(true);
    }

    /// <summary>Completes the close handshake the server began, so it need not wait out its own timeout.</summary>
    public async Task AnswerServerCloseAsync(SocketConnection connection)
    {
        // The writer stops when the connection breaks; only then may the close frame be sent. A
        // writer stuck in a send the transport cannot interrupt (websocket-sharp's) must not hold
        // this reader, and with it the reconnect, forever: past the grace the close goes unanswered.
        if (!await WithinCloseGraceAsync(connection.Writer).ConfigureAwait(false))
        {
            log.Debug($"The send under way to {Uri} did not end within {ConnectionSupervisor.CloseGrace.TotalSeconds:0.###} s; the server's close goes unanswered.");
            return;
        }

        using var wait = new CancellationTokenSource(ConnectionSupervisor.CloseGrace);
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

    private async Task WriteLoopAsync(SocketConnection connection)
    {
        await connection.Started.Task.ConfigureAwait(false);
        try
        {
            if (!await AuthenticateAsync(connection).ConfigureAwait(false))
            {
                return;
            }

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
            if (connection.AwaitingAuthentication)
            {
                // A bridge that refuses the auth closes the connection, and a send may fail on
                // that before the reader has read the close: the reader says which it was.
                await WithinCloseGraceAsync(connection.BreakReported).ConfigureAwait(false);
            }

            if (!connection.IsBroken)
            {
                log.Error($"Sending to {Uri} failed; the connection is lost.", e);
                broken(connection, e as RosConnectionException ?? new RosConnectionException(Uri, "sending failed: " + e.Message, e), false);
            }
        }
    }

    /// <summary>Awaits <paramref name="task"/> for at most the close's grace.</summary>
    /// <returns>Whether it ended in time.</returns>
    private static async Task<bool> WithinCloseGraceAsync(Task task)
    {
        using var wait = new CancellationTokenSource(ConnectionSupervisor.CloseGrace);
        try
        {
            await Waits.WaitAsync(task, wait.Token).ConfigureAwait(false);
            return true;
        }
        catch (OperationCanceledException) when (wait.IsCancellationRequested)
        {
            // Not in time: go on without it.
            Waits.Observe(task);
            return false;
        }
    }

    /// <summary>
    /// Writes the connection's <c>auth</c>, whole (a bridge reads the first message as an
    /// <c>auth</c> and would refuse a fragment), before every replayed announcement and queued
    /// message, then confirms it with a round trip.
    /// </summary>
    /// <returns>Whether the connection may go on.</returns>
    private async Task<bool> AuthenticateAsync(SocketConnection connection)
    {
        byte[]? auth;
        try
        {
            auth = authentication.ForConnection(connection.Restore, connection.Number);
        }
#pragma warning disable CA1031 // The user's factory may throw anything; the socket closes saying so.
        catch (Exception e)
#pragma warning restore CA1031
        {
            log.Error($"Could not make the authentication for {Uri}.", e);
            refused(new RosConnectionException(Uri, "RosSocketOptions.Authenticate failed: " + e.Message, e));
            return false;
        }

        if (auth is null)
        {
            return true;
        }

        connection.AwaitingAuthentication = true;
        await protocol.SendAsync(auth, connection.Token).ConfigureAwait(false);
        Waits.Observe(ConfirmAsync(connection));
        return true;
    }

    /// <summary>
    /// Waits for the bridge to answer a call sent after the <c>auth</c> (and after the replay):
    /// rosbridge sends nothing for an accepted <c>auth</c>, and closes the connection on a refused one.
    /// </summary>
    private async Task ConfirmAsync(SocketConnection connection)
    {
        try
        {
            await hooks.PingAsync(options.ConnectTimeout, connection.Token).ConfigureAwait(false);
            log.Debug($"Authenticated on {Uri}.");
        }
        catch (RosTimeoutException)
        {
            log.Warn($"{Uri} did not answer within {options.ConnectTimeout.TotalSeconds:0.###} s of the authentication; it is taken as accepted.");
        }
        finally
        {
            // Whichever way it went, a later close by the server is no longer the refusal.
            connection.AwaitingAuthentication = false;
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
                    if (!closing() && !token.IsCancellationRequested)
                    {
                        log.Warn($"The connection to {Uri} was closed by the server.");
                        broken(connection, new RosConnectionException(Uri, "the connection was lost"), true);
                        await AnswerServerCloseAsync(connection).ConfigureAwait(false);
                    }

                    return;
                }

                connection.Received();
                hooks.Received(message);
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
            if (closing())
            {
                log.Debug($"Receiving ended while closing: {e.Message}");
                return;
            }

            // A transport's own RosConnectionException already says why in words; keep it as the reason.
            RosConnectionException reason = e as RosConnectionException ?? new RosConnectionException(Uri, "the connection was lost: " + e.Message, e);
            log.Error($"Receiving from {Uri} failed; the connection is lost: {reason.Cause}.", e);
            broken(connection, reason, false);
        }
    }
}

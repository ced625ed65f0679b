namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// Declares a connection lost once the server has sent nothing for the keep-alive's interval
/// plus its timeout, probing it once the interval has passed.
/// </summary>
/// <remarks>
/// One mechanism in the socket rather than WebSocket pings in each transport: it works on
/// every <see cref="Protocols.IProtocol"/>, a user's own included, and on netstandard2.1, where
/// ClientWebSocket has no ping timeout; and since any frame counts, a server busy sending is
/// never probed at all. The probe is a refused service call (see <see cref="RosSocket.PingAsync"/>),
/// which every rosbridge answers; it goes through the writer like any message, and its answer
/// is just one more frame. Nothing here touches the connection's state except through
/// the socket's callback, which handles a break once, whoever reports it first.
/// </remarks>
internal static class KeepAliveWatch
{
    /// <summary>Watches <paramref name="connection"/> until it ends or is found silent too long.</summary>
    /// <param name="connection">The connection, whose frames count as signs of life.</param>
    /// <param name="keepAlive">How long a silence is allowed, before the probe and after it.</param>
    /// <param name="probe">Sends a probe that must be answered within the given time; it must not throw or block.</param>
    /// <param name="silentTooLong">Told how long the server was silent, once, when the connection is lost.</param>
    public static async Task RunAsync(SocketConnection connection, KeepAliveOptions keepAlive, Action<TimeSpan, CancellationToken> probe, Action<TimeSpan> silentTooLong)
    {
        await connection.Started.Task.ConfigureAwait(false);
        CancellationToken token = connection.Token;
        TimeSpan limit = keepAlive.Interval + keepAlive.Timeout;
        long probedAfter = 0;
        try
        {
            while (!token.IsCancellationRequested)
            {
                long last = connection.LastReceived;
                TimeSpan silent = SocketConnection.Since(last);
                if (silent >= limit)
                {
                    silentTooLong(silent);
                    return;
                }

                TimeSpan wait = keepAlive.Interval - silent;
                if (silent >= keepAlive.Interval)
                {
                    // One probe per silence: a frame that arrives starts a new one.
                    if (probedAfter != last)
                    {
                        probedAfter = last;
                        probe(keepAlive.Timeout, token);
                    }

                    wait = limit - silent;
                }

                await Task.Delay(wait > TimeSpan.FromMilliseconds(1) ? wait : TimeSpan.FromMilliseconds(1), token).ConfigureAwait(false);
            }
        }
        catch (OperationCanceledException)
        {
            // The connection ended.
        }
    }
}

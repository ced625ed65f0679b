namespace RosSharp.Bridge;

using System;
using System.Threading;

/// <summary>
/// A connection's <see cref="RosBridgeServerOptions.IdleTimeout"/>: a timer that looks, when the
/// timeout may have passed, whether anything came from the client since; if nothing did it says
/// so, else it looks again when the timeout would pass, counted from the last frame.
/// </summary>
/// <remarks>
/// Needs no lock: the read loop only stamps the time of the last frame and the timer only reads
/// it; the timer re-arms only itself.
/// </remarks>
internal sealed class IdleTimeout
{
    private readonly TimeSpan? timeout;
    private readonly TimeProvider clock;
    private Action<TimeSpan>? idle;

    // When the last frame came from the client (a TimeProvider timestamp); written by the read
    // loop, read by the timer.
    private long lastReceived;

    // The timer while the connection runs.
    private volatile ITimer? timer;

    /// <summary>An idle timeout of <paramref name="timeout"/>; none when <c>null</c>.</summary>
    public IdleTimeout(TimeSpan? timeout, TimeProvider clock)
    {
        this.timeout = timeout;
        this.clock = clock;
    }

    /// <summary>
    /// Counts the quiet from now and, with a timeout, starts the timer, which calls
    /// <paramref name="onIdle"/> with the timeout once nothing came for that long. Disposing
    /// what is returned (<c>null</c> without a timeout) stops it.
    /// </summary>
    public IDisposable? Start(Action<TimeSpan> onIdle)
    {
        Received();
        if (timeout is not { } span)
        {
            return null;
        }

        idle = onIdle;
        ITimer started = clock.CreateTimer(static state => ((IdleTimeout)state!).Check(), this, span, Timeout.InfiniteTimeSpan);
        timer = started;
        return started;
    }

    /// <summary>Something came from the client just now (or the bridge has stopped not reading it, which is not the client's silence).</summary>
    public void Received() => Volatile.Write(ref lastReceived, clock.GetTimestamp());

    private void Check()
    {
        TimeSpan span = timeout!.Value;
        TimeSpan quiet = clock.GetElapsedTime(Volatile.Read(ref lastReceived));
        if (quiet < span)
        {
            try
            {
                timer?.Change(span - quiet, Timeout.InfiniteTimeSpan);
            }
            catch (ObjectDisposedException)
            {
                // The connection is over.
            }

            return;
        }

        idle!(span);
    }
}

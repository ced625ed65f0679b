namespace RosSharp.Bridge;

using System;
using System.Globalization;
using System.Threading;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeProtocol;

/// <summary>
/// Tells a client that does not keep up, and the log, how many of its topic and feedback
/// messages were dropped: at most once per interval, and a drop inside the interval arms a timer,
/// so the count left at the end of a burst is told too. The last count goes to the log when the
/// connection ends (<see cref="Stop"/>).
/// </summary>
internal sealed class DropReporter
{
    private const string Kind = "Dropped messages for a client that does not keep up";

    private readonly long number;
    private readonly string remote;
    private readonly long maxSendQueueBytes;
    private readonly Func<long> droppedSoFar;
    private readonly Action<string> warnClient;
    private readonly ILogger logger;
    private readonly TimeProvider clock;
    private readonly RepeatLimiter limiter;

    // Drops are counted by whichever thread queued for the client (any sender's read loop) and
    // by the timer; the lock keeps the timer armed once per burst and each dropped message in
    // exactly one report. Nothing is awaited or logged under it.
    private readonly object gate = new();
    private ITimer? timer;
    private long reported;
    private bool armed;

    /// <summary>
    /// Reports for client <paramref name="number"/> at <paramref name="remote"/>, whose send
    /// queue holds <paramref name="maxSendQueueBytes"/> and has dropped
    /// <paramref name="droppedSoFar"/> messages in all; <paramref name="warnClient"/> queues a
    /// warning to the client and must not block.
    /// </summary>
    public DropReporter(long number, string remote, long maxSendQueueBytes, Func<long> droppedSoFar, Action<string> warnClient, ILogger logger, TimeSpan interval, TimeProvider clock)
    {
        this.number = number;
        this.remote = remote;
        this.maxSendQueueBytes = maxSendQueueBytes;
        this.droppedSoFar = droppedSoFar;
        this.warnClient = warnClient;
        this.logger = logger;
        this.clock = clock;
        long start = clock.GetTimestamp();
        limiter = new RepeatLimiter(interval, () => clock.GetElapsedTime(start));
    }

    /// <summary>One or more messages were dropped just now: reports them, or arms the timer to.</summary>
    public void Dropped()
    {
        if (limiter.Admit(Kind, out _))
        {
            Report(toClient: true);
            return;
        }

        lock (gate)
        {
            if (armed)
            {
                return;
            }

            armed = true;
            timer ??= clock.CreateTimer(static state => ((DropReporter)state!).Due(), this, Timeout.InfiniteTimeSpan, Timeout.InfiniteTimeSpan);
            timer.Change(limiter.Interval, Timeout.InfiniteTimeSpan);
        }
    }

    /// <summary>The connection ended: no more reports from the timer, and what was not reported yet goes to the log.</summary>
    public void Stop()
    {
        lock (gate)
        {
            timer?.Dispose();
            timer = null;
            armed = true; // no more reports from the timer
        }

        Report(toClient: false);
    }

    private void Due()
    {
        lock (gate)
        {
            if (timer is null)
            {
                return; // Stopped; the last count is logged there.
            }

            armed = false;
        }

        // Admitted unless the timer fired a little early; then it is armed again.
        Dropped();
    }

    // Never blocks on the client: the warning is queued as a message that is not dropped.
    private void Report(bool toClient)
    {
        long total;
        long count;
        lock (gate)
        {
            total = droppedSoFar();
            count = total - reported;
            reported = total;
        }

        if (count <= 0)
        {
            return;
        }

        logger.LogWarning("Client {Number} ({Remote}) is not keeping up: dropped {Count} topic and feedback messages ({Total} in all) as its send queue of {Bytes} bytes was full.", number, remote, count, total, maxSendQueueBytes);
        if (toClient)
        {
            warnClient(string.Create(CultureInfo.InvariantCulture, $"Dropped {count} topic and feedback messages to this client ({total} in all): it reads slower than they come and its send queue of {maxSendQueueBytes} bytes was full; each subscription kept its newest messages (no more than its queue_length, if it set one)."));
        }
    }
}

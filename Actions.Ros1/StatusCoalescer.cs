namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// Publishes a server's status array on change, at most once per interval: the first change after
/// a quiet interval goes out at once, every further change within the interval is folded into one
/// publication at its end. Each publication reads the goals when it is made, so it is never older
/// than what was published before it.
/// </summary>
/// <remarks>
/// Every array lists every goal, so one per change makes a burst of N goals cost N² entries to
/// serialize and parse (1,000 concurrent goals took 40 s and 1.4 GB). actionlib's own server also
/// publishes on each change; a client learns nothing from a state that a later array of the same
/// interval replaces, and every goal's end reaches it in its result first.
/// No lock: three states, changed by compare-and-swap.
/// </remarks>
internal sealed class StatusCoalescer
{
    private const int Idle = 0;
    private const int Waiting = 1;
    private const int Changed = 2;

    private readonly Action publish;
    private readonly TimeSpan interval;
    private readonly Func<TimeSpan, Task> delay;
    private readonly Action<Exception> failed;
    private int state;

    /// <param name="publish">Reads the goals and publishes the array.</param>
    /// <param name="interval">The shortest time between two publications on change.</param>
    /// <param name="delay">Waits an interval; a test's own to step time by hand.</param>
    /// <param name="failed">Hears an exception from <paramref name="publish"/> at the end of an interval, which has no caller to throw to.</param>
    public StatusCoalescer(Action publish, TimeSpan interval, Func<TimeSpan, Task> delay, Action<Exception> failed)
    {
        this.publish = publish;
        this.interval = interval;
        this.delay = delay;
        this.failed = failed;
    }

    /// <summary>Whether no interval is running: the next change is published at once.</summary>
    internal bool IsIdle => Volatile.Read(ref state) == Idle;

    /// <summary>Something changed: publishes now if the last publication is an interval old, else once the interval is over.</summary>
    public void Request()
    {
        while (true)
        {
            switch (Volatile.Read(ref state))
            {
                case Idle:
                    if (Interlocked.CompareExchange(ref state, Waiting, Idle) == Idle)
                    {
                        // The interval starts first: a publication that throws must not leave it unstarted.
                        _ = WaitOutAsync();
                        publish();
                        return;
                    }

                    break;
                case Waiting:
                    if (Interlocked.CompareExchange(ref state, Changed, Waiting) == Waiting)
                    {
                        return;
                    }

                    break;
                default:
                    // Already due at the end of the interval.
                    return;
            }
        }
    }

    private async Task WaitOutAsync()
    {
        while (true)
        {
            await delay(interval).ConfigureAwait(false);
            if (Interlocked.CompareExchange(ref state, Idle, Waiting) == Waiting)
            {
                return;
            }

            // Changed meanwhile: only Request moves Waiting to Changed, and nothing leaves Changed but here.
            Volatile.Write(ref state, Waiting);
            try
            {
                publish();
            }
#pragma warning disable CA1031 // The loop must go on, or no change would be published again.
            catch (Exception e)
#pragma warning restore CA1031
            {
                failed(e);
            }
        }
    }
}

namespace RosSharp.RosBridgeProtocol;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;

/// <summary>
/// Rate-limits repeated warnings, per kind: the first of a kind goes out at once, later ones
/// within <see cref="Interval"/> are only counted, and the next one after the interval goes out
/// after a summary of the count. A peer that repeats bad input without bound (a fragment bomb)
/// then costs a few log lines, not one per frame. Shared by the client's <c>LogSink</c>
/// and the bridge's per-connection logging. Thread-safe; the lock guards only the dictionary.
/// </summary>
public sealed class RepeatLimiter
{
    /// <summary>The interval a socket and a bridge connection use unless told otherwise.</summary>
    public static readonly TimeSpan DefaultInterval = TimeSpan.FromSeconds(10);

    private readonly Func<TimeSpan> now;
    private readonly Dictionary<string, Window> windows = new(StringComparer.Ordinal);

    /// <summary>A limiter over <paramref name="interval"/>, timed by <paramref name="clock"/> (a monotonic clock unless given; tests pass a fake).</summary>
    public RepeatLimiter(TimeSpan interval, Func<TimeSpan>? clock = null)
    {
        if (interval < TimeSpan.Zero)
        {
            throw new ArgumentOutOfRangeException(nameof(interval), interval, "The interval must not be negative.");
        }

        Interval = interval;
        if (clock is null)
        {
            var watch = Stopwatch.StartNew();
            clock = () => watch.Elapsed;
        }

        now = clock;
    }

    /// <summary>How long after a logged warning others of its kind are only counted; zero logs every one.</summary>
    public TimeSpan Interval { get; }

    /// <summary>
    /// Records one warning of kind <paramref name="key"/> (stable per call site, not the varying
    /// text); <c>true</c> when it is to be logged. <paramref name="summary"/> is then non-null when
    /// warnings of that kind were held back before it, and is to be logged first.
    /// </summary>
    public bool Admit(string key, out string? summary)
    {
        summary = null;
        if (Interval == TimeSpan.Zero)
        {
            return true;
        }

        TimeSpan at = now();
        lock (windows)
        {
            if (windows.TryGetValue(key, out Window? window) && at - window.Start < Interval)
            {
                window.Suppressed++;
                return false;
            }

            if (window is { Suppressed: > 0 })
            {
                summary = Summary(key, window.Suppressed);
            }

            windows[key] = new Window(at);
            return true;
        }
    }

    /// <summary>The summaries of every kind with warnings held back, which are forgotten; called when the socket or connection closes so no count is lost.</summary>
    public IReadOnlyList<string> Flush()
    {
        var summaries = new List<string>();
        lock (windows)
        {
            foreach (KeyValuePair<string, Window> entry in windows)
            {
                if (entry.Value.Suppressed > 0)
                {
                    summaries.Add(Summary(entry.Key, entry.Value.Suppressed));
                    entry.Value.Suppressed = 0;
                }
            }
        }

        return summaries;
    }

    private string Summary(string key, long count) =>
        string.Format(CultureInfo.InvariantCulture, "{0}: … and {1} more like it in the last {2:0.###} s.", key, count, Interval.TotalSeconds);

    private sealed class Window(TimeSpan start)
    {
        public TimeSpan Start { get; } = start;

        public long Suppressed { get; set; }
    }
}

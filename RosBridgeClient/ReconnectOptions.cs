namespace RosSharp.RosBridgeClient;

using System;

/// <summary>
/// Whether and how a <see cref="RosSocket"/> opens a new connection after an open one breaks.
/// Immutable; derive variants with <c>with</c>. A socket closed by its user never reconnects, and
/// neither does one whose first connection attempt failed.
/// </summary>
public sealed record ReconnectOptions
{
    /// <summary>Off (as ROS# behaves), 0.5 s doubling up to 10 s, unlimited attempts, queue up to 1,000 publishes.</summary>
    public static ReconnectOptions Default { get; } = new();

    /// <summary>On, with the other settings of <see cref="Default"/>.</summary>
    public static ReconnectOptions On { get; } = new() { Enabled = true };

    /// <summary>
    /// Whether the socket reconnects. Off by default so that a socket still closes, and its
    /// <see cref="RosSocket.Completion"/> still fires, when the server goes away — programs that
    /// exit or fail over on that keep doing so.
    /// </summary>
    public bool Enabled { get; init; }

    /// <summary>The wait before the first attempt; each later attempt waits twice as long as the one before, up to <see cref="MaxDelay"/>.</summary>
    public TimeSpan InitialDelay { get; init; } = TimeSpan.FromMilliseconds(500);

    /// <summary>The longest wait between two attempts.</summary>
    public TimeSpan MaxDelay { get; init; } = TimeSpan.FromSeconds(10);

    /// <summary>
    /// The share of each wait that is random, from 0 (none) to 1, so that many clients of one
    /// restarted bridge do not all come back at the same instant. Each wait lies between
    /// <c>(1 - Jitter)</c> times and the whole of its nominal length.
    /// </summary>
    public double Jitter { get; init; } = 0.5;

    /// <summary>How many attempts are made before the socket gives up and closes; <c>null</c> for no limit.</summary>
    public int? MaxAttempts { get; init; }

    /// <summary>What <see cref="RosSocket.Publish"/> does while the socket is reconnecting.</summary>
    public PublishWhileReconnecting WhileReconnecting { get; init; } = PublishWhileReconnecting.Queue;

    /// <summary>
    /// How many publishes may wait for the new connection in <see cref="PublishWhileReconnecting.Queue"/>
    /// mode; one more fails with <see cref="RosSendQueueFullException"/>, and nothing queued is dropped
    /// for it. <see cref="RosSocketOptions.MaxQueuedPublishBytes"/> bounds them as well, as while
    /// connected: past it a plain <see cref="RosSocket.Publish"/> waits, then drops the oldest.
    /// </summary>
    public int MaxQueuedPublishes { get; init; } = 1000;

    /// <summary>The wait before attempt <paramref name="attempt"/> (from 1), given a random number in [0, 1).</summary>
    internal TimeSpan DelayBefore(int attempt, double random)
    {
        double nominal = InitialDelay.TotalMilliseconds * Math.Pow(2, Math.Min(attempt - 1, 30));
        nominal = Math.Min(nominal, MaxDelay.TotalMilliseconds);
        double jitter = Math.Max(0, Math.Min(1, Jitter));
        return TimeSpan.FromMilliseconds(Math.Max(0, nominal * (1 - (jitter * random))));
    }
}

namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Diagnostics;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// Counts the messages a subscriber receives in one run and times them: the rate is taken from
/// the arrival of the last warm-up message to the last arrival, on the receiving side only, so it
/// is the rate at which messages came through, whoever published them and however they queued.
/// </summary>
public sealed class ArrivalCounter
{
    private readonly int warmup;
    private readonly TaskCompletionSource<bool> all = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private int arrived;
    private long started;
    private long last;

    /// <param name="warmup">How many of the first arrivals are not timed.</param>
    /// <param name="expected">How many messages the publisher sends, warm-up included.</param>
    public ArrivalCounter(int warmup, int expected)
    {
        this.warmup = warmup;
        Expected = expected;
    }

    public int Expected { get; }

    public int Arrived => Volatile.Read(ref arrived);

    /// <summary>Counts one message; called by the receiving side, from any thread.</summary>
    public void Arrive()
    {
        long now = Stopwatch.GetTimestamp();
        int n = Interlocked.Increment(ref arrived);
        Volatile.Write(ref last, now);
        if (n == warmup)
        {
            Volatile.Write(ref started, now);
        }

        if (n == Expected)
        {
            all.TrySetResult(true);
        }
    }

    /// <summary>
    /// Waits until every message has arrived, or none arrived for <paramref name="quiet"/> (the rest
    /// are then lost), or <paramref name="timeout"/> passed; returns what arrived of
    /// <paramref name="sent"/> and the rate of the timed ones.
    /// </summary>
    public async Task<LoopResult> ResultAsync(int sent, TimeSpan quiet, TimeSpan timeout)
    {
        var clock = Stopwatch.StartNew();
        int seen = -1;
        var still = Stopwatch.StartNew();
        while (Arrived < Math.Min(sent, Expected) && clock.Elapsed < timeout)
        {
            int now = Arrived;
            if (now != seen)
            {
                seen = now;
                still.Restart();
            }
            else if (still.Elapsed > quiet)
            {
                break;
            }

            await Task.WhenAny(all.Task, Task.Delay(50)).ConfigureAwait(false);
        }

        int got = Arrived;
        long from = Volatile.Read(ref started);
        double seconds = from == 0 ? double.NaN : Stopwatch.GetElapsedTime(from, Volatile.Read(ref last)).TotalSeconds;
        double rate = got > warmup ? (got - warmup) / seconds : 0;
        return new LoopResult(sent - warmup, got - Math.Min(got, warmup), Math.Max(0, sent - got), rate);
    }
}

namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Diagnostics;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Samples.Fibonacci;

/// <summary>One goal of a Fibonacci order, sent and awaited to its end: the sequence when it succeeded, null otherwise.</summary>
public delegate Task<int[]?> SendGoal(int order, CancellationToken cancellationToken);

/// <summary>Latency percentiles of sequential goals.</summary>
public sealed record LatencyResult(int Goals, double P50Milliseconds, double P99Milliseconds, int Lost, int Wrong);

/// <summary>Many goals at once on one server.</summary>
public sealed record ConcurrentResult(int Goals, TimeSpan Wall, long PeakWorkingSet, int Lost, int Wrong)
{
    public double GoalsPerSecond => Goals / Wall.TotalSeconds;
}

/// <summary>The two action measurements, the same for either dialect: only how one goal is sent differs.</summary>
public static class GoalRuns
{
    /// <summary>Sends <paramref name="goals"/> goals of order 1 one after the other and times each round trip.</summary>
    public static async Task<LatencyResult> SequentialAsync(SendGoal send, int goals, int warmup)
    {
        using var limit = new CancellationTokenSource(Workload.Timeout);
        int[] expected = FibonacciSequence.Of(1);
        for (int i = 0; i < warmup; i++)
        {
            await send(1, limit.Token);
        }

        var samples = new double[goals];
        int lost = 0, wrong = 0;
        for (int i = 0; i < goals; i++)
        {
            long start = Stopwatch.GetTimestamp();
            int[]? sequence = await send(1, limit.Token);
            samples[i] = Stopwatch.GetElapsedTime(start).TotalMilliseconds;
            Tally(sequence, expected, ref lost, ref wrong);
        }

        Array.Sort(samples);
        return new LatencyResult(goals, Percentile(samples, 0.50), Percentile(samples, 0.99), lost, wrong);
    }

    /// <summary>The orders concurrent goals cycle through (1–46, the whole int32 range): each result is checked against its own, and each goal sends order feedback messages.</summary>
    public const int MaxConcurrentOrder = FibonacciSequence.MaxOrder;

    /// <summary>Sends <paramref name="goals"/> goals at once, orders 1 to <see cref="MaxConcurrentOrder"/> in turn, and checks each result against its own order.</summary>
    public static async Task<ConcurrentResult> ConcurrentAsync(SendGoal send, int goals)
    {
        using var limit = new CancellationTokenSource(Workload.Timeout);
        using var peak = new PeakWorkingSet();
        var clock = Stopwatch.StartNew();
        Task<int[]?>[] running = Enumerable.Range(0, goals).Select(i => SafeSend(send, OrderOf(i), limit.Token)).ToArray();
        int[]?[] sequences = await Task.WhenAll(running);
        TimeSpan wall = clock.Elapsed;
        int lost = 0, wrong = 0;
        for (int i = 0; i < goals; i++)
        {
            Tally(sequences[i], FibonacciSequence.Of(OrderOf(i)), ref lost, ref wrong);
        }

        return new ConcurrentResult(goals, wall, peak.Stop(), lost, wrong);
    }

    private static int OrderOf(int i) => (i % MaxConcurrentOrder) + 1;

    private static async Task<int[]?> SafeSend(SendGoal send, int order, CancellationToken cancellationToken)
    {
        // Start every goal before awaiting any, and count a failed one as lost rather than end the run.
        await Task.Yield();
        try
        {
            return await send(order, cancellationToken);
        }
        catch (Exception e) when (e is OperationCanceledException or TimeoutException or RosBridgeClient.RosConnectionException)
        {
            return null;
        }
    }

    private static void Tally(int[]? sequence, int[] expected, ref int lost, ref int wrong)
    {
        if (sequence is null)
        {
            lost++;
        }
        else if (!sequence.AsSpan().SequenceEqual(expected))
        {
            wrong++;
        }
    }

    private static double Percentile(double[] sorted, double p) => sorted[Math.Min(sorted.Length - 1, (int)Math.Ceiling(p * sorted.Length) - 1)];
}

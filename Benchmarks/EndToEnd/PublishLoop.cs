namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Threading.Tasks;

/// <summary>
/// One throughput measurement: a publisher's plain loop of <c>warmup + count</c> publish calls,
/// as a user writes it (no pacing, no window), into a subscriber that counts what arrives.
/// </summary>
public static class PublishLoop
{
    /// <summary>How long nothing may arrive before the messages still missing count as lost.</summary>
    public static TimeSpan Quiet { get; } = TimeSpan.FromSeconds(5);

    /// <summary>
    /// Runs <paramref name="loop"/> (given how many to publish; it returns how many it published,
    /// once its calls have returned) and counts with <paramref name="count"/> what arrives.
    /// </summary>
    public static async Task<LoopResult> RunAsync(Action<ArrivalCounter> count, int warmup, int measured, Func<int, Task<int>> loop)
    {
        var counter = new ArrivalCounter(warmup, warmup + measured);
        count(counter);
        // Off the caller's thread: a plain Publish blocks when its outgoing queue is full, as it would a user's loop.
        int sent = await Task.Run(() => loop(warmup + measured)).ConfigureAwait(false);
        return await counter.ResultAsync(sent, Quiet, Workload.Timeout).ConfigureAwait(false);
    }

    /// <summary>The median of <paramref name="rounds"/> runs of <paramref name="run"/>, their messages summed (issue 15: medians of 3 rounds).</summary>
    public static async Task<LoopResult> MedianAsync(Func<Task<LoopResult>> run, int rounds = 3)
    {
        var results = new LoopResult[rounds];
        for (int i = 0; i < rounds; i++)
        {
            results[i] = await run().ConfigureAwait(false);
        }

        return LoopResult.Median(results);
    }
}

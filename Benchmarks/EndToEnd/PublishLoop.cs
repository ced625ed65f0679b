namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Collections.Generic;
using System.Linq;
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

    /// <summary>
    /// Each of <paramref name="runs"/> <paramref name="rounds"/> times, one after the other in each
    /// round, and the median of each with its messages summed (the method's medians of 3 rounds).
    /// Interleaved, so a burst of load on a shared machine falls on one round of every row, and
    /// the ratios between rows, measured minutes apart otherwise, hold better.
    /// </summary>
    public static async Task<Dictionary<string, LoopResult>> MediansAsync(IReadOnlyList<(string Name, Func<Task<LoopResult>> Run)> runs, int rounds = 3)
    {
        var results = runs.ToDictionary(r => r.Name, _ => new LoopResult[rounds]);
        for (int round = 0; round < rounds; round++)
        {
            foreach ((string name, Func<Task<LoopResult>> run) in runs)
            {
                Console.Error.WriteLine($"[{DateTime.Now:HH:mm:ss}] round {round + 1}: {name}");
                results[name][round] = await run().ConfigureAwait(false);
            }
        }

        return results.ToDictionary(r => r.Key, r => LoopResult.Median(r.Value));
    }
}

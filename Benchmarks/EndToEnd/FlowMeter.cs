namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Threading.Tasks;

/// <summary>
/// A warm-up run then a measured run, each through a fresh <see cref="FlowWindow"/>; the receiving
/// side calls <see cref="Received"/> and need not know which run is under way.
/// </summary>
public sealed class FlowMeter
{
    private volatile FlowWindow? current;

    /// <summary>Counts one receipt in the run under way.</summary>
    public void Received() => current!.Received();

    /// <summary>Sends <paramref name="warmup"/> then <paramref name="count"/> messages with <paramref name="send"/> and returns the measured run's rate per second.</summary>
    public async Task<double> RatePerSecondAsync(int warmup, int count, int window, Func<Task> send, TimeSpan timeout)
    {
        TimeSpan elapsed = TimeSpan.Zero;
        foreach (int n in new[] { warmup, count })
        {
            using var flow = new FlowWindow(window, n);
            current = flow;
            elapsed = await flow.RunAsync(send, timeout).ConfigureAwait(false);
        }

        return count / elapsed.TotalSeconds;
    }
}

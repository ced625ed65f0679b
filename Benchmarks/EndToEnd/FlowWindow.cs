namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Diagnostics;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// Keeps at most a fixed number of messages between sender and receiver, so every system under
/// test runs at its own sustainable rate instead of filling unbounded queues, and times the run
/// from the first send to the last receipt.
/// </summary>
public sealed class FlowWindow : IDisposable
{
    private readonly SemaphoreSlim slots;
    private readonly TaskCompletionSource<bool> done = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private readonly int expected;
    private int received;

    public FlowWindow(int window, int expected)
    {
        slots = new SemaphoreSlim(window, window);
        this.expected = expected;
        if (expected == 0)
        {
            done.TrySetResult(true);
        }
    }

    /// <summary>Waits for a free slot before a send.</summary>
    public Task BeforeSendAsync(CancellationToken cancellationToken) => slots.WaitAsync(cancellationToken);

    /// <summary>Counts one receipt and frees its slot.</summary>
    public void Received()
    {
        if (Interlocked.Increment(ref received) == expected)
        {
            done.TrySetResult(true);
        }

        slots.Release();
    }

    public void Dispose() => slots.Dispose();

    /// <summary>Sends <paramref name="expected"/> messages with <paramref name="send"/> and returns how long until the last was received.</summary>
    public async Task<TimeSpan> RunAsync(Func<Task> send, TimeSpan timeout)
    {
        using var limit = new CancellationTokenSource(timeout);
        var clock = Stopwatch.StartNew();
        for (int i = 0; i < expected; i++)
        {
            await BeforeSendAsync(limit.Token).ConfigureAwait(false);
            await send().ConfigureAwait(false);
        }

        await done.Task.WaitAsync(limit.Token).ConfigureAwait(false);
        return clock.Elapsed;
    }
}

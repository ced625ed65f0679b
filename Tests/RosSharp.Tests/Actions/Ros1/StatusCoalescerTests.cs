namespace RosSharp.Tests.Actions.Ros1;

using System;
using System.Collections.Concurrent;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.Tests.Support;
using Xunit;

/// <summary>The ROS 1 server's status publication on change, with time stepped by hand: one array at once, then at most one per interval.</summary>
public class StatusCoalescerTests
{
    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);
    private readonly ConcurrentQueue<TaskCompletionSource<bool>> intervals = new();
    private int published;

    [Fact]
    public async Task A_burst_of_changes_within_an_interval_is_one_array_at_once_and_one_at_its_end()
    {
        StatusCoalescer coalescer = Create();

        for (int i = 0; i < 1000; i++)
        {
            coalescer.Request();
        }

        await AssertOneAtOnceAndOneFoldedAsync(coalescer);

        // After the quiet interval, the next change goes out at once.
        coalescer.Request();
        Assert.Equal(3, Volatile.Read(ref published));
    }

    [Fact]
    public async Task A_single_change_is_published_once_and_at_once()
    {
        StatusCoalescer coalescer = Create();

        coalescer.Request();

        Assert.Equal(1, Volatile.Read(ref published));
        await EndIntervalAsync();
        await Poll.UntilAsync(() => coalescer.IsIdle, "the coalescer to go idle", Bound);
        Assert.Equal(1, Volatile.Read(ref published));
    }

    [Fact]
    public async Task Changes_from_many_threads_are_never_left_unpublished()
    {
        StatusCoalescer coalescer = Create();
        var changed = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        Task[] writers = new Task[4];
        for (int w = 0; w < writers.Length; w++)
        {
            writers[w] = Task.Run(async () =>
            {
                await changed.Task;
                for (int i = 0; i < 500; i++)
                {
                    coalescer.Request();
                }
            });
        }

        changed.TrySetResult(true);
        await Task.WhenAll(writers).WaitAsync(Bound);

        // The interval never ended during the burst: one array at its start, one for all the rest.
        await AssertOneAtOnceAndOneFoldedAsync(coalescer);
    }

    private StatusCoalescer Create() => new(
        () => Interlocked.Increment(ref published),
        TimeSpan.FromMilliseconds(50),
        _ =>
        {
            var interval = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
            intervals.Enqueue(interval);
            return interval.Task;
        },
        e => throw new InvalidOperationException("publishing failed", e));

    /// <summary>One array went out at the first change; ending the interval publishes the rest once, and a quiet interval after it nothing.</summary>
    private async Task AssertOneAtOnceAndOneFoldedAsync(StatusCoalescer coalescer)
    {
        Assert.Equal(1, Volatile.Read(ref published));
        await EndIntervalAsync();
        await Poll.UntilAsync(() => Volatile.Read(ref published) == 2, "the folded changes to be published", Bound);
        await EndIntervalAsync();
        await Poll.UntilAsync(() => coalescer.IsIdle, "the coalescer to go idle", Bound);
        Assert.Equal(2, Volatile.Read(ref published));
    }

    private async Task EndIntervalAsync()
    {
        await Poll.UntilAsync(() => !intervals.IsEmpty, "an interval to be waiting", Bound);
        Assert.True(intervals.TryDequeue(out TaskCompletionSource<bool>? interval));
        interval!.TrySetResult(true);
    }
}

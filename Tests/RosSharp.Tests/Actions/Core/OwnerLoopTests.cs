namespace RosSharp.Tests.Actions.Core;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using Xunit;

[TestKind(Kind.Unit)]
public sealed class OwnerLoopTests
{
    private static readonly TimeSpan Timeout = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task Events_from_many_threads_are_handled_one_at_a_time_each_poster_in_order()
    {
        var seen = new List<(int Poster, int Index)>();
        int inside = 0;
        int overlapped = 0;
        var loop = new OwnerLoop<(int, int)>(
            async e =>
            {
                if (Interlocked.Increment(ref inside) != 1)
                {
                    Interlocked.Increment(ref overlapped);
                }

                seen.Add(e); // no lock: the loop is the only writer, which is what is tested
                if (e.Item2 % 100 == 0)
                {
                    await Task.Yield();
                }

                Interlocked.Decrement(ref inside);
            },
            (_, e) => throw new InvalidOperationException("unexpected failure", e));

        await Task.WhenAll(Enumerable.Range(0, 4).Select(p => Task.Run(() =>
        {
            for (int i = 0; i < 1000; i++)
            {
                Assert.True(loop.Post((p, i)));
            }
        })));
        await loop.WhenIdleAsync().WaitAsync(Timeout);

        Assert.Equal(0, overlapped);
        Assert.Equal(4000, seen.Count);
        foreach (IGrouping<int, (int Poster, int Index)> poster in seen.GroupBy(s => s.Poster))
        {
            Assert.Equal(Enumerable.Range(0, 1000), poster.Select(s => s.Index));
        }
    }

    [Fact]
    public async Task A_handler_that_throws_is_reported_and_the_next_event_is_still_handled()
    {
        var handled = new ConcurrentQueue<int>();
        var failures = new ConcurrentQueue<(int, Exception)>();
        var loop = new OwnerLoop<int>(
            e => e == 2 ? throw new InvalidOperationException("two") : Record(handled, e),
            (e, x) => failures.Enqueue((e, x)));

        loop.Post(1);
        loop.Post(2);
        loop.Post(3);
        await loop.WhenIdleAsync().WaitAsync(Timeout);

        Assert.Equal(new[] { 1, 3 }, handled);
        (int failedEvent, Exception error) = Assert.Single(failures);
        Assert.Equal(2, failedEvent);
        Assert.Equal("two", error.Message);
    }

    [Fact]
    public async Task Complete_handles_what_was_posted_then_refuses_more()
    {
        var handled = new ConcurrentQueue<int>();
        var gate = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        var loop = new OwnerLoop<int>(
            async e =>
            {
                await gate.Task;
                handled.Enqueue(e);
            },
            (_, x) => throw x);

        loop.Post(1);
        loop.Post(2);
        loop.Complete();
        Assert.False(loop.Post(3));
        Assert.False(loop.Completion.IsCompleted);

        gate.SetResult();
        await loop.Completion.WaitAsync(Timeout);
        await loop.WhenIdleAsync().WaitAsync(Timeout); // a barrier after the end completes at once

        Assert.Equal(new[] { 1, 2 }, handled);
    }

    private static ValueTask Record(ConcurrentQueue<int> into, int value)
    {
        into.Enqueue(value);
        return ValueTask.CompletedTask;
    }
}

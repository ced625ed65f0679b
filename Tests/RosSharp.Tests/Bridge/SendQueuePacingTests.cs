namespace RosSharp.Tests.Bridge;

using System;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Time.Testing;
using RosSharp.Bridge;
using Xunit;

// The send queue's side of backpressure: past half its bound it asks senders to wait until its
// writer has brought it back down, and gives up on a writer that does not do so in time.
[TestKind(Kind.Unit)]
public class SendQueuePacingTests
{
    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(1);

    [Fact(Timeout = 10_000)]
    public async Task A_sender_waits_past_the_high_water_mark_and_goes_on_once_the_writer_has_taken_the_queue_down_to_the_low_water_mark()
    {
        var clock = new FakeTimeProvider();
        var queue = new SendQueue(maxBytes: 100);
        var lane = new SendQueue.Lane();
        queue.EnqueueDroppable(new byte[30], lane);
        queue.EnqueueDroppable(new byte[20], lane);
        Assert.False(queue.NeedsRoom); // 50 of 100: at the mark, not past it

        queue.EnqueueDroppable(new byte[10], lane);
        Assert.True(queue.NeedsRoom);
        Task<bool> waiting = queue.WaitForRoomAsync(Bound, clock, CancellationToken.None).AsTask();
        Assert.False(waiting.IsCompleted);

        Assert.True(queue.TryDequeue(out _)); // 30 left: under the high-water mark, above the low (25)
        Assert.False(waiting.IsCompleted);
        Assert.True(queue.TryDequeue(out _)); // 10 left: the sender goes on with room for more than one
        Assert.True(await waiting.WaitAsync(TimeSpan.FromSeconds(5)));
        Assert.False(queue.NeedsRoom);
        Assert.Equal(0, queue.Dropped);
    }

    [Fact(Timeout = 10_000)]
    public async Task A_wait_that_times_out_gives_the_writer_up_until_it_has_taken_the_queue_down_to_the_low_water_mark()
    {
        var clock = new FakeTimeProvider();
        var queue = new SendQueue(maxBytes: 100);
        var lane = new SendQueue.Lane();
        for (int n = 0; n < 8; n++)
        {
            queue.EnqueueDroppable(new byte[10], lane);
        }

        Task<bool> waiting = queue.WaitForRoomAsync(Bound, clock, CancellationToken.None).AsTask();
        clock.Advance(Bound - TimeSpan.FromMilliseconds(1));
        Assert.False(waiting.IsCompleted);
        clock.Advance(TimeSpan.FromMilliseconds(1));
        Assert.False(await waiting.WaitAsync(TimeSpan.FromSeconds(5)));

        // Given up on: nobody is asked to wait, and a wait returns at once, until it comes down.
        Assert.False(queue.NeedsRoom);
        Assert.True(await queue.WaitForRoomAsync(Bound, clock, CancellationToken.None));
        for (int n = 0; n < 5; n++)
        {
            queue.TryDequeue(out _);
        }

        queue.EnqueueDroppable(new byte[30], lane); // 60 again, but it has not been down to 25 yet
        Assert.False(queue.NeedsRoom);
        for (int n = 0; n < 4; n++)
        {
            queue.TryDequeue(out _); // empty: paced again
        }

        queue.EnqueueDroppable(new byte[60], lane);
        Assert.True(queue.NeedsRoom);
    }

    [Fact(Timeout = 10_000)]
    public async Task A_zero_time_left_gives_up_at_once_and_completing_the_queue_releases_its_waiters()
    {
        var clock = new FakeTimeProvider();
        var stalled = new SendQueue(maxBytes: 100);
        stalled.EnqueueDroppable(new byte[60], new SendQueue.Lane());
        Assert.False(await stalled.WaitForRoomAsync(TimeSpan.Zero, clock, CancellationToken.None));

        var closing = new SendQueue(maxBytes: 100);
        closing.EnqueueKept(new byte[60]); // kept messages count towards the mark too
        Assert.True(closing.NeedsRoom);
        Task<bool> waiting = closing.WaitForRoomAsync(Bound, clock, CancellationToken.None).AsTask();
        Assert.False(waiting.IsCompleted);
        closing.Complete();
        Assert.True(await waiting.WaitAsync(TimeSpan.FromSeconds(5)));
        Assert.False(closing.NeedsRoom);
    }
}

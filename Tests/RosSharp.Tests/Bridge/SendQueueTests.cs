namespace RosSharp.Tests.Bridge;

using System.Collections.Generic;
using System.Linq;
using System.Text;
using System.Threading.Tasks;
using RosSharp.Bridge;
using Xunit;

[TestKind(Kind.Unit)]
public class SendQueueTests
{
    [Fact]
    public void Below_the_byte_bound_nothing_is_dropped_however_many_messages_wait()
    {
        var queue = new SendQueue(maxBytes: 1024 * 1024);
        var lane = new SendQueue.Lane(queueLength: 1);

        for (int n = 0; n < 50_000; n++)
        {
            Assert.Equal(SendOutcome.Queued, queue.EnqueueDroppable(new byte[10], lane));
        }

        Assert.Equal(50_000, queue.Count);
        Assert.Equal(500_000, queue.Bytes);
        Assert.Equal(0, queue.Dropped);
    }

    [Fact]
    public void A_message_that_does_not_fit_takes_the_room_of_the_lane_holding_most_so_a_busy_lane_cannot_crowd_out_a_quiet_one()
    {
        var queue = new SendQueue(maxBytes: 9);
        var busy = new SendQueue.Lane();
        var quiet = new SendQueue.Lane();
        foreach (string item in new[] { "a_1", "a_2", "a_3" })
        {
            queue.EnqueueDroppable(Bytes(item), busy);
        }

        Assert.Equal(SendOutcome.QueuedAfterDropping, queue.EnqueueDroppable(Bytes("b_1"), quiet));
        Assert.Equal(SendOutcome.QueuedAfterDropping, queue.EnqueueDroppable(Bytes("a_4"), busy));
        Assert.Equal(SendOutcome.QueuedAfterDropping, queue.EnqueueDroppable(Bytes("a_5"), busy));

        Assert.Equal(new[] { "b_1", "a_4", "a_5" }, Drain(queue));
        Assert.Equal(3, queue.Dropped);
    }

    [Fact]
    public void A_message_whose_own_lane_holds_most_and_has_nothing_older_is_dropped_itself()
    {
        var queue = new SendQueue(maxBytes: 9);
        var small = new SendQueue.Lane();
        queue.EnqueueDroppable(Bytes("aaa"), small);
        queue.EnqueueDroppable(Bytes("bbb"), small);

        Assert.Equal(SendOutcome.Dropped, queue.EnqueueDroppable(Bytes("cccccccc"), new SendQueue.Lane()));

        Assert.Equal(new[] { "aaa", "bbb" }, Drain(queue));
        Assert.Equal(1, queue.Dropped);
    }

    [Fact]
    public void While_backed_up_a_lane_keeps_its_newest_queue_length_messages_until_the_writer_has_caught_up()
    {
        var queue = new SendQueue(maxBytes: 10);
        var latest = new SendQueue.Lane(queueLength: 2);
        var other = new SendQueue.Lane();
        for (int n = 0; n < 9; n++)
        {
            queue.EnqueueDroppable(Bytes(n.ToString()), latest);
        }

        queue.EnqueueDroppable(Bytes("x"), other);
        Assert.Equal(0, queue.Dropped);

        // The eleventh byte backs the queue up: the lane keeps only its newest two, the other lane loses nothing.
        queue.EnqueueDroppable(Bytes("9"), latest);
        queue.EnqueueDroppable(Bytes("10"), latest);

        Assert.Equal(new[] { "x", "9", "10" }, Drain(queue));
        Assert.Equal(9, queue.Dropped);

        // Caught up: a burst that fits is kept whole again.
        for (int n = 0; n < 10; n++)
        {
            queue.EnqueueDroppable(Bytes("y"), latest);
        }

        Assert.Equal(10, queue.Count);
        Assert.Equal(9, queue.Dropped);
    }

    [Fact]
    public void Messages_that_must_not_be_lost_stay_in_order_among_dropped_topic_messages()
    {
        var queue = new SendQueue(maxBytes: 4);
        var lane = new SendQueue.Lane();

        foreach (string item in new[] { "t1", "R1", "t2", "t3", "R2", "t4", "t5" })
        {
            _ = item[0] == 't' ? queue.EnqueueDroppable(Bytes(item), lane) : queue.EnqueueKept(Bytes(item));
        }

        Assert.Equal(new[] { "R1", "R2", "t4", "t5" }, Drain(queue));
        Assert.Equal(3, queue.Dropped);
    }

    [Fact]
    public void Kept_messages_past_their_allowance_are_refused_as_an_overflow_not_dropped_silently()
    {
        var queue = new SendQueue(maxBytes: 2);

        Assert.Equal(SendOutcome.Queued, queue.EnqueueKept(new byte[1]));
        Assert.Equal(SendOutcome.Queued, queue.EnqueueKept(new byte[1]));
        Assert.Equal(SendOutcome.Overflow, queue.EnqueueKept(new byte[1]));
        Assert.Equal(0, queue.Dropped);
    }

    [Fact]
    public void A_message_larger_than_the_bound_goes_when_nothing_else_waits()
    {
        var queue = new SendQueue(maxBytes: 10);
        var lane = new SendQueue.Lane();

        Assert.Equal(SendOutcome.Queued, queue.EnqueueDroppable(new byte[50], lane));
        Assert.Equal(SendOutcome.QueuedAfterDropping, queue.EnqueueDroppable(new byte[60], lane));

        Assert.Equal(60, queue.Bytes);
        Assert.Equal(1, queue.Dropped);
    }

    [Fact]
    public void A_stalled_writer_with_a_queue_length_of_one_holds_one_message_after_a_hundred_thousand()
    {
        var queue = new SendQueue(maxBytes: 100);
        var lane = new SendQueue.Lane(queueLength: 1);

        for (int n = 0; n < 100_000; n++)
        {
            queue.EnqueueDroppable(Bytes(n.ToString("D8")), lane);
        }

        Assert.Equal(1, queue.Count);
        Assert.Equal(new[] { "00099999" }, Drain(queue));
        Assert.Equal(99_999, queue.Dropped);
    }

    [Fact]
    public async Task A_completed_queue_hands_out_what_it_holds_and_refuses_more()
    {
        var queue = new SendQueue(maxBytes: 1024);
        queue.EnqueueKept(Bytes("last"));

        queue.Complete();

        Assert.Equal(SendOutcome.Closed, queue.EnqueueDroppable(new byte[1], new SendQueue.Lane()));
        Assert.True(await queue.WaitToReadAsync(default));
        Assert.Equal(new[] { "last" }, Drain(queue));
        Assert.False(await queue.WaitToReadAsync(default));
    }

    private static byte[] Bytes(string text) => Encoding.UTF8.GetBytes(text);

    private static List<string> Drain(SendQueue queue)
    {
        var items = new List<string>();
        while (queue.TryDequeue(out byte[] item))
        {
            items.Add(Encoding.UTF8.GetString(item));
        }

        return items;
    }
}

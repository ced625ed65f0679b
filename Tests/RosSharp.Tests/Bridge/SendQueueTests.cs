namespace RosSharp.Tests.Bridge;

using System.Collections.Generic;
using System.Linq;
using System.Text;
using System.Threading.Tasks;
using RosSharp.Bridge;
using Xunit;

public class SendQueueTests
{
    [Fact]
    public void A_full_queue_drops_its_oldest_topic_messages_but_keeps_every_reply_in_order()
    {
        var queue = new SendQueue(maxMessages: 3, maxBytes: 1024 * 1024);

        foreach (string item in new[] { "t1", "R1", "t2", "t3", "R2", "t4", "t5" })
        {
            queue.Enqueue(Encoding.UTF8.GetBytes(item), mayDrop: item[0] == 't');
        }

        Assert.Equal(new[] { "R1", "t3", "R2", "t4", "t5" }, Drain(queue));
        Assert.Equal(2, queue.Dropped);
    }

    [Fact]
    public void The_byte_bound_drops_topic_messages_too_but_never_the_newest()
    {
        var queue = new SendQueue(maxMessages: 100, maxBytes: 10);

        queue.Enqueue(new byte[6], mayDrop: true);
        queue.Enqueue(new byte[6], mayDrop: true);
        queue.Enqueue(new byte[50], mayDrop: true);

        Assert.Equal(1, queue.Count);
        Assert.Equal(2, queue.Dropped);
    }

    [Fact]
    public void Replies_past_the_bound_are_refused_as_an_overflow_not_dropped_silently()
    {
        var queue = new SendQueue(maxMessages: 2, maxBytes: 1024);

        Assert.Equal(SendOutcome.Queued, queue.Enqueue(new byte[1], mayDrop: false));
        Assert.Equal(SendOutcome.Queued, queue.Enqueue(new byte[1], mayDrop: false));
        Assert.Equal(SendOutcome.Overflow, queue.Enqueue(new byte[1], mayDrop: false));
        Assert.Equal(0, queue.Dropped);
    }

    [Fact]
    public async Task A_completed_queue_hands_out_what_it_holds_and_refuses_more()
    {
        var queue = new SendQueue(maxMessages: 10, maxBytes: 1024);
        queue.Enqueue(Encoding.UTF8.GetBytes("last"), mayDrop: false);

        queue.Complete();

        Assert.Equal(SendOutcome.Closed, queue.Enqueue(new byte[1], mayDrop: true));
        Assert.True(await queue.WaitToReadAsync(default));
        Assert.Equal(new[] { "last" }, Drain(queue));
        Assert.False(await queue.WaitToReadAsync(default));
    }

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

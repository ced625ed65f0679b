namespace RosSharp.Bridge;

using System.Collections.Generic;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;

/// <summary>
/// One client's bounded queue of outgoing messages, read by its single writer loop. Topic
/// traffic and ROS 2 action feedback may be dropped, oldest first, when the bounds are reached
/// (feedback is a stream like a topic, and ROS 1 feedback is a topic); everything else (service
/// calls and responses, action goals, cancels and results, status messages) is kept, because
/// losing one would leave a call or a goal hanging. Messages leave in the order they came.
/// </summary>
internal sealed class SendQueue
{
    private readonly object gate = new();
    private readonly Queue<Entry> droppable = new();
    private readonly Queue<Entry> kept = new();

    // Rung after every change; capacity 1 is enough because the reader looks at both queues after each ring.
    private readonly Channel<bool> doorbell = Channel.CreateBounded<bool>(new BoundedChannelOptions(1) { FullMode = BoundedChannelFullMode.DropWrite, SingleReader = true });
    private readonly int maxMessages;
    private readonly long maxBytes;
    private long droppableBytes;
    private long keptBytes;
    private long sequence;
    private long dropped;
    private bool completed;

    public SendQueue(int maxMessages, long maxBytes)
    {
        this.maxMessages = maxMessages;
        this.maxBytes = maxBytes;
    }

    /// <summary>How many droppable messages were dropped so far to keep within the bounds.</summary>
    public long Dropped => Interlocked.Read(ref dropped);

    /// <summary>How many messages wait now.</summary>
    public int Count
    {
        get
        {
            lock (gate)
            {
                return droppable.Count + kept.Count;
            }
        }
    }

    /// <summary>Queues one message; with <paramref name="mayDrop"/>, older droppable messages make room for it.</summary>
    public SendOutcome Enqueue(byte[] message, bool mayDrop)
    {
        int droppedNow = 0;
        lock (gate)
        {
            if (completed)
            {
                return SendOutcome.Closed;
            }

            if (mayDrop)
            {
                droppable.Enqueue(new Entry(sequence++, message));
                droppableBytes += message.Length;

                // The newest message always stays, however large, so a big one is not lost to its own size.
                while (droppable.Count > 1 && (droppable.Count > maxMessages || droppableBytes > maxBytes))
                {
                    droppableBytes -= droppable.Dequeue().Bytes.Length;
                    droppedNow++;
                }

                dropped += droppedNow;
            }
            else
            {
                if (kept.Count > 0 && (kept.Count >= maxMessages || keptBytes + message.Length > maxBytes))
                {
                    return SendOutcome.Overflow;
                }

                kept.Enqueue(new Entry(sequence++, message));
                keptBytes += message.Length;
            }
        }

        doorbell.Writer.TryWrite(true);
        return droppedNow > 0 ? SendOutcome.QueuedAfterDropping : SendOutcome.Queued;
    }

    /// <summary>The oldest waiting message, if any.</summary>
    public bool TryDequeue(out byte[] message)
    {
        lock (gate)
        {
            bool fromKept = kept.Count > 0 && (droppable.Count == 0 || kept.Peek().Sequence < droppable.Peek().Sequence);
            if (fromKept)
            {
                message = kept.Dequeue().Bytes;
                keptBytes -= message.Length;
                return true;
            }

            if (droppable.Count > 0)
            {
                message = droppable.Dequeue().Bytes;
                droppableBytes -= message.Length;
                return true;
            }

            message = null!;
            return false;
        }
    }

    /// <summary>Waits until a message is queued (<c>true</c>) or the queue is completed and empty (<c>false</c>).</summary>
    public async ValueTask<bool> WaitToReadAsync(CancellationToken cancellationToken)
    {
        while (true)
        {
            lock (gate)
            {
                if (droppable.Count + kept.Count > 0)
                {
                    return true;
                }

                if (completed)
                {
                    return false;
                }
            }

            await doorbell.Reader.ReadAsync(cancellationToken).ConfigureAwait(false);
        }
    }

    /// <summary>Accepts no more messages; those already queued are still handed out.</summary>
    public void Complete()
    {
        lock (gate)
        {
            completed = true;
        }

        doorbell.Writer.TryWrite(true);
    }

    private readonly record struct Entry(long Sequence, byte[] Bytes);
}

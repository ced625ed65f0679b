namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;

/// <summary>
/// One client's queue of outgoing messages, bounded by bytes and read by its single writer loop.
/// Messages leave in the order they came.
/// </summary>
/// <remarks>
/// <para>
/// Messages that must not be lost (service calls and responses, action goals, cancels and
/// results, status messages) are queued as <em>kept</em>: never dropped, with an allowance of
/// their own of the same size; past it the queue reports an overflow (the client is then
/// disconnected rather than left waiting for a reply that was thrown away).
/// </para>
/// <para>
/// Topic messages and action feedback are queued in a <see cref="Lane"/>, one per subscription.
/// While they fit in the bound nothing is dropped, however many they are, so a burst to a client
/// that reads as fast as it can arrives whole. Once one would not fit the queue is <em>backed
/// up</em> until its writer has sent every droppable message — the state in which rosbridge's
/// socket stops taking messages and each subscription's <c>queue_length</c> buffer fills. While
/// backed up, a lane with a <see cref="Lane.QueueLength"/> of N ≥ 1 keeps only its newest N
/// messages waiting, as rosbridge's queue handler does; and a message that does not fit takes
/// the room of the oldest messages of the lane that holds the most bytes, itself included, so
/// one busy topic cannot crowd out a quiet one (every lane keeps its share, and its newest
/// messages). When its own lane is that one and has nothing older to give up, the message is
/// dropped itself. A message larger than the whole bound is still sent when no other droppable
/// message waits, so a big one is not lost to its own size.
/// </para>
/// <para>
/// Before it comes to that, the sender is asked to wait: past the <em>high-water mark</em> (half
/// the bound) <see cref="NeedsRoom"/> is <c>true</c> and <see cref="WaitForRoomAsync"/> waits
/// until the writer has taken the queue down to the <em>low-water mark</em> (a quarter of the
/// bound), so a sender goes on with room for many messages rather than waking for each one. A
/// wait that times out marks the queue <em>unpaced</em> — no sender waits for it again until its
/// writer has brought it down to the low-water mark — so a client that has stopped reading costs
/// each sender one bounded wait, not one per message.
/// </para>
/// </remarks>
internal sealed class SendQueue
{
    // Dropped entries stay in the order queue as holes until the writer passes them; past this
    // many (and more holes than live entries) the queue is rebuilt, so a stalled writer cannot
    // let the holes grow without bound.
    private const int CompactAfter = 4096;

    private readonly object gate = new();
    private Queue<Entry> droppable = new();
    private readonly Queue<Entry> kept = new();
    private readonly HashSet<Lane> active = new();

    // Rung after every change; capacity 1 is enough because the reader looks at both queues after each ring.
    private readonly Channel<bool> doorbell = Channel.CreateBounded<bool>(new BoundedChannelOptions(1) { FullMode = BoundedChannelFullMode.DropWrite, SingleReader = true });
    private readonly long maxBytes;
    private readonly long highWater;
    private readonly long lowWater;
    private TaskCompletionSource? room;
    private bool unpaced;
    private long droppableBytes;
    private int droppableCount;
    private int holes;
    private long keptBytes;
    private long sequence;
    private long dropped;
    private bool backedUp;
    private bool completed;

    public SendQueue(long maxBytes)
    {
        this.maxBytes = maxBytes;
        highWater = maxBytes / 2;
        lowWater = maxBytes / 4;
    }

    /// <summary>How many droppable messages were dropped so far to keep within the bound.</summary>
    public long Dropped => Interlocked.Read(ref dropped);

    /// <summary>How many messages wait now.</summary>
    public int Count
    {
        get
        {
            lock (gate)
            {
                return droppableCount + kept.Count;
            }
        }
    }

    /// <summary>How many bytes wait now.</summary>
    public long Bytes
    {
        get
        {
            lock (gate)
            {
                return droppableBytes + keptBytes;
            }
        }
    }

    /// <summary>
    /// Whether a sender should wait (<see cref="WaitForRoomAsync"/>) before it queues more: the
    /// queue is past its high-water mark, its writer has not been given up on, and it is open.
    /// </summary>
    public bool NeedsRoom
    {
        get
        {
            lock (gate)
            {
                return PastHighWater && !unpaced && !completed;
            }
        }
    }

    private bool PastHighWater => droppableBytes + keptBytes > highWater;

    /// <summary>
    /// Waits, when the queue is past its high-water mark, until the writer has taken it down to its low-water mark, the queue is
    /// completed, or <paramref name="timeout"/> passes; <c>false</c> on the timeout, after which
    /// the queue is unpaced (see <see cref="SendQueue"/>). A zero timeout gives up at once.
    /// </summary>
    public async ValueTask<bool> WaitForRoomAsync(TimeSpan timeout, TimeProvider clock, CancellationToken cancellationToken)
    {
        Task waited;
        lock (gate)
        {
            if (!PastHighWater || unpaced || completed)
            {
                return true;
            }

            room ??= new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
            waited = room.Task;
        }

        try
        {
            await waited.WaitAsync(timeout, clock, cancellationToken).ConfigureAwait(false);
            return true;
        }
        catch (TimeoutException)
        {
            lock (gate)
            {
                // Not down at the low-water mark in time, where the wait would have ended: given up.
                if (droppableBytes + keptBytes > lowWater && !completed)
                {
                    unpaced = true;
                    return false;
                }
            }

            return true; // the room came as the time ran out
        }
    }

    /// <summary>Queues one message that must not be lost; <see cref="SendOutcome.Overflow"/> when such messages already fill their allowance.</summary>
    public SendOutcome EnqueueKept(byte[] message)
    {
        lock (gate)
        {
            if (completed)
            {
                return SendOutcome.Closed;
            }

            if (kept.Count > 0 && keptBytes + message.Length > maxBytes)
            {
                return SendOutcome.Overflow;
            }

            kept.Enqueue(new Entry(sequence++, message, null));
            keptBytes += message.Length;
        }

        doorbell.Writer.TryWrite(true);
        return SendOutcome.Queued;
    }

    /// <summary>Queues one message of <paramref name="lane"/>, dropping by the rules above when the queue is backed up.</summary>
    public SendOutcome EnqueueDroppable(byte[] message, Lane lane)
    {
        bool droppedOthers = false;
        lock (gate)
        {
            if (completed)
            {
                return SendOutcome.Closed;
            }

            if (droppableBytes + message.Length > maxBytes)
            {
                backedUp = true;
            }

            if (backedUp)
            {
                int queueLength = lane.QueueLength;
                while (queueLength > 0 && lane.Waiting.Count >= queueLength)
                {
                    DropOldest(lane);
                    droppedOthers = true;
                }

                while (droppableBytes + message.Length > maxBytes && droppableCount > 0)
                {
                    Lane largest = Largest(lane, message.Length);
                    if (largest == lane && lane.Waiting.Count == 0)
                    {
                        Interlocked.Increment(ref dropped);
                        return SendOutcome.Dropped;
                    }

                    DropOldest(largest);
                    droppedOthers = true;
                }
            }

            var entry = new Entry(sequence++, message, lane);
            droppable.Enqueue(entry);
            lane.Waiting.Enqueue(entry);
            lane.Bytes += message.Length;
            active.Add(lane);
            droppableBytes += message.Length;
            droppableCount++;
        }

        doorbell.Writer.TryWrite(true);
        return droppedOthers ? SendOutcome.QueuedAfterDropping : SendOutcome.Queued;
    }

    /// <summary>The oldest waiting message, if any.</summary>
    public bool TryDequeue(out byte[] message)
    {
        lock (gate)
        {
            while (droppable.Count > 0 && droppable.Peek().Bytes is null)
            {
                droppable.Dequeue();
                holes--;
            }

            bool fromKept = kept.Count > 0 && (droppable.Count == 0 || kept.Peek().Sequence < droppable.Peek().Sequence);
            if (fromKept)
            {
                message = kept.Dequeue().Bytes!;
                keptBytes -= message.Length;
                Taken();
                return true;
            }

            if (droppable.Count > 0)
            {
                Entry entry = droppable.Dequeue();

                // The oldest live entry of all is the oldest of its lane too.
                message = entry.Bytes!;
                Left(entry.Lane!, message.Length);
                droppableBytes -= message.Length;
                if (--droppableCount == 0)
                {
                    // Everything that was waiting is out: as rosbridge's socket taking messages again.
                    backedUp = false;
                }

                Taken();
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
                if (droppableCount + kept.Count > 0)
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
        TaskCompletionSource? waiting;
        lock (gate)
        {
            completed = true;
            waiting = room;
            room = null;
        }

        waiting?.TrySetResult();
        doorbell.Writer.TryWrite(true);
    }

    // Under the lock, after the writer took a message: down at the low-water mark, waiting
    // senders go on and an unpaced queue is paced again.
    private void Taken()
    {
        if (droppableBytes + keptBytes > lowWater)
        {
            return;
        }

        unpaced = false;
        if (room is { } waiting)
        {
            room = null;
            waiting.TrySetResult(); // continuations run asynchronously, not under this lock
        }
    }

    // The lane with the most bytes waiting, counting the new message into its own lane's.
    private Lane Largest(Lane own, int incoming)
    {
        Lane largest = own;
        long most = own.Bytes + incoming;
        foreach (Lane other in active)
        {
            if (other.Bytes > most)
            {
                largest = other;
                most = other.Bytes;
            }
        }

        return largest;
    }

    // Takes the oldest message of `lane` out of its accounting (the writer sent it, or it is dropped).
    private void Left(Lane lane, int length)
    {
        lane.Waiting.Dequeue();
        lane.Bytes -= length;
        if (lane.Waiting.Count == 0)
        {
            active.Remove(lane);
        }
    }

    private void DropOldest(Lane lane)
    {
        Entry entry = lane.Waiting.Peek();
        Left(lane, entry.Bytes!.Length);
        droppableBytes -= entry.Bytes!.Length;
        droppableCount--;
        entry.Bytes = null;
        holes++;
        Interlocked.Increment(ref dropped);
        if (holes > CompactAfter && holes > droppableCount)
        {
            var live = new Queue<Entry>(droppableCount);
            foreach (Entry waiting in droppable)
            {
                if (waiting.Bytes is not null)
                {
                    live.Enqueue(waiting);
                }
            }

            droppable = live;
            holes = 0;
        }
    }

    /// <summary>
    /// The messages of one subscription (or one stream of action feedback) in a client's queue.
    /// Touched only under its queue's lock, except <see cref="QueueLength"/>.
    /// </summary>
    public sealed class Lane
    {
        private int queueLength;

        public Lane(int queueLength = 0)
        {
            this.queueLength = queueLength;
        }

        /// <summary>How many of its messages may wait while the queue is backed up; 0 bounds them only by bytes.</summary>
        public int QueueLength
        {
            get => Volatile.Read(ref queueLength);
            set => Volatile.Write(ref queueLength, value);
        }

        internal Queue<Entry> Waiting { get; } = new();

        internal long Bytes { get; set; }
    }

    internal sealed class Entry(long sequence, byte[]? bytes, Lane? lane)
    {
        public long Sequence { get; } = sequence;

        /// <summary>The message; <c>null</c> once dropped.</summary>
        public byte[]? Bytes { get; set; } = bytes;

        public Lane? Lane { get; } = lane;
    }
}

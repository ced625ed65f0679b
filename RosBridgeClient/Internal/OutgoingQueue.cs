namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Threading;
using System.Threading.Tasks;

/// <summary>How an add to an <see cref="OutgoingQueue{T}"/> went.</summary>
internal enum QueueAdd
{
    /// <summary>The item is queued.</summary>
    Added,

    /// <summary>The queue is completed; nothing more goes out.</summary>
    Closed,

    /// <summary>The count limit the caller passed is reached (publishes waiting for a new connection).</summary>
    CountFull,

    /// <summary>The queue is full of publishes that may not be dropped, so this one was dropped (and counted).</summary>
    DroppedItself,
}

/// <summary>
/// A socket's outgoing messages, for its one writer: one FIFO, so everything goes out in the
/// order it was sent, in which only publishes count against a bound by bytes. Anything else (an
/// advertisement, a subscription, a call, a goal, an auth) is exempt: never refused for room, never
/// kept waiting, never dropped. A publish waits for room — asynchronously, or blocking for a
/// bounded time — and a plain one then makes room by dropping the oldest droppable publishes still
/// queued. One lock guards everything; it is held only for a few field updates, never across an
/// await (a blocked publish waits on it with <see cref="Monitor.Wait(object, int)"/>, which
/// releases it).
/// </summary>
/// <typeparam name="T">What the writer takes.</typeparam>
internal sealed class OutgoingQueue<T>
{
    private readonly object gate = new();
    private readonly Queue<Entry> entries = new();

    // The droppable entries still queued, oldest first: its head is always the oldest one neither
    // written nor dropped, because both writing and dropping take from the front.
    private readonly Queue<Entry> droppable = new();
    private readonly long maxBytes;
    private readonly Action<T>? dropped;
    private long bytes;
    private int publishes;
    private long droppedCount;
    private bool completed;

    // Set when a blocked publish gave up waiting: until the writer takes a publish again, later
    // ones drop at once instead of each blocking its caller for the whole wait.
    private bool stalled;
    private int blocked;
    private TaskCompletionSource<bool>? readable;
    private TaskCompletionSource<bool>? room;

    /// <summary>A queue that holds at most <paramref name="maxBytes"/> bytes of publishes (one larger publish alone still fits); <paramref name="dropped"/> gets each publish it drops.</summary>
    public OutgoingQueue(long maxBytes, Action<T>? dropped = null)
    {
        this.dropped = dropped;
        if (maxBytes < 1)
        {
            throw new ArgumentOutOfRangeException(nameof(maxBytes), maxBytes, "The bound must be at least 1 byte.");
        }

        this.maxBytes = maxBytes;
    }

    /// <summary>The bytes of the publishes queued now.</summary>
    public long QueuedBytes
    {
        get
        {
            lock (gate)
            {
                return bytes;
            }
        }
    }

    /// <summary>The publishes queued now.</summary>
    public int QueuedPublishes
    {
        get
        {
            lock (gate)
            {
                return publishes;
            }
        }
    }

    /// <summary>How many plain publishes are blocked now, waiting for room.</summary>
    public int Blocked => Volatile.Read(ref blocked);

    /// <summary>How many publishes were dropped since the queue was made.</summary>
    public long Dropped => Interlocked.Read(ref droppedCount);

    /// <summary>Queues <paramref name="item"/>, which is no publish, regardless of the bound; <c>false</c> once the queue is completed.</summary>
    public bool TryAdd(T item)
    {
        lock (gate)
        {
            if (completed)
            {
                return false;
            }

            Append(new Entry(item, 0, publish: false, canDrop: false));
            return true;
        }
    }

    /// <summary>
    /// Queues a publish of <paramref name="size"/> bytes that must not be lost or wait (an
    /// actionlib goal, cancel or result): it counts as queued bytes but is exempt from the bound.
    /// </summary>
    public QueueAdd AddExemptPublish(T item, long size, int? maxCount)
    {
        lock (gate)
        {
            if (Refused(maxCount) is { } refused)
            {
                return refused;
            }

            Append(new Entry(item, size, publish: true, canDrop: false));
            return QueueAdd.Added;
        }
    }

    /// <summary>Queues a publish once there is room for it; it is never dropped.</summary>
    /// <exception cref="OperationCanceledException"><paramref name="cancellationToken"/> was canceled before there was room; nothing was queued.</exception>
    public ValueTask<QueueAdd> AddPublishAsync(T item, long size, int? maxCount, CancellationToken cancellationToken)
    {
        cancellationToken.ThrowIfCancellationRequested();
        lock (gate)
        {
            if (TryAddWaiting(item, size, maxCount, out QueueAdd result, out _))
            {
                return new ValueTask<QueueAdd>(result);
            }
        }

        return new ValueTask<QueueAdd>(AddPublishSlowAsync(item, size, maxCount, cancellationToken));
    }

    /// <summary>
    /// Queues a plain publish: waits, blocking the caller at most <paramref name="wait"/>, for room;
    /// without room then, drops the oldest droppable publishes until it fits, or drops itself
    /// when none is left to drop. <paramref name="droppedNow"/> says how many were dropped.
    /// </summary>
    public QueueAdd AddPublish(T item, long size, int? maxCount, TimeSpan wait, out int droppedNow)
    {
        droppedNow = 0;
        long start = Stopwatch.GetTimestamp();
        lock (gate)
        {
            while (true)
            {
                if (Refused(maxCount) is { } refused)
                {
                    return refused;
                }

                if (Fits(size))
                {
                    Append(new Entry(item, size, publish: true, canDrop: true));
                    return QueueAdd.Added;
                }

                TimeSpan left = wait - TimeSpan.FromSeconds((Stopwatch.GetTimestamp() - start) / (double)Stopwatch.Frequency);
                if (stalled || left <= TimeSpan.Zero)
                {
                    break;
                }

                // Woken when the writer has freed a quarter of the bound, or the queue completes.
                blocked++;
                bool woken = Monitor.Wait(gate, left);
                blocked--;
                if (!woken)
                {
                    stalled = true;
                }
            }

            while (!Fits(size) && droppable.Count > 0)
            {
                Entry oldest = droppable.Dequeue();
                oldest.Dropped = true;
                dropped?.Invoke(oldest.Item);
                oldest.Item = default!;
                bytes -= oldest.Size;
                publishes--;
                droppedNow++;
            }

            QueueAdd outcome = QueueAdd.Added;
            if (Fits(size))
            {
                Append(new Entry(item, size, publish: true, canDrop: true));
            }
            else
            {
                droppedNow++;
                dropped?.Invoke(item);
                outcome = QueueAdd.DroppedItself;
            }

            Interlocked.Add(ref droppedCount, droppedNow);
            return outcome;
        }
    }

    /// <summary>Completes when an item can be taken (<c>true</c>) or the queue is completed and empty (<c>false</c>).</summary>
    public async ValueTask<bool> WaitToTakeAsync(CancellationToken cancellationToken)
    {
        while (true)
        {
            Task signal;
            lock (gate)
            {
                SkipDropped();
                if (entries.Count > 0)
                {
                    return true;
                }

                if (completed)
                {
                    return false;
                }

                readable ??= new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
                signal = readable.Task;
            }

            await Waits.WaitAsync(signal, cancellationToken).ConfigureAwait(false);
        }
    }

    /// <summary>Takes the oldest item not dropped; after completion too, to drain what was left.</summary>
    public bool TryTake(out T item) => TryTake(out item, out _);

    /// <summary>
    /// <see cref="TryTake(out T)"/>, saying also whether more is queued behind the item taken (a
    /// dropped entry not yet skipped may count as more: the writer then only flushes a little later).
    /// </summary>
    public bool TryTake(out T item, out bool more)
    {
        more = false;
        lock (gate)
        {
            SkipDropped();
            if (entries.Count == 0)
            {
                item = default!;
                return false;
            }

            Entry entry = entries.Dequeue();
            if (entry.CanDrop)
            {
                // The oldest live droppable entry is this one (see the field's remark).
                droppable.Dequeue();
            }

            if (entry.Publish)
            {
                bytes -= entry.Size;
                publishes--;
                stalled = false;
                // Waiting publishes are woken once a quarter of the bound is free, not on every
                // take: a loop that outruns the connection then refills the queue in one go
                // instead of trading the lock with the writer, a wake-up per message.
                if (bytes <= maxBytes - (maxBytes / 4))
                {
                    WakeWaiters();
                }
            }

            item = entry.Item;
            more = entries.Count > 0;
            return true;
        }
    }

    /// <summary>Refuses every later add and wakes every waiter; what is queued can still be taken.</summary>
    public void Complete()
    {
        lock (gate)
        {
            completed = true;
            readable?.TrySetResult(true);
            readable = null;
            WakeWaiters();
        }
    }

    private async Task<QueueAdd> AddPublishSlowAsync(T item, long size, int? maxCount, CancellationToken cancellationToken)
    {
        while (true)
        {
            Task? signal;
            lock (gate)
            {
                if (TryAddWaiting(item, size, maxCount, out QueueAdd result, out signal))
                {
                    return result;
                }
            }

            await Waits.WaitAsync(signal!, cancellationToken).ConfigureAwait(false);
        }
    }

    /// <summary>Under the lock: queues a publish that waits for room, or hands out the signal to wait on.</summary>
    private bool TryAddWaiting(T item, long size, int? maxCount, out QueueAdd result, out Task? signal)
    {
        signal = null;
        if (Refused(maxCount) is { } refused)
        {
            result = refused;
            return true;
        }

        if (Fits(size))
        {
            Append(new Entry(item, size, publish: true, canDrop: false));
            result = QueueAdd.Added;
            return true;
        }

        room ??= new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        signal = room.Task;
        result = default;
        return false;
    }

    private QueueAdd? Refused(int? maxCount) =>
        completed ? QueueAdd.Closed : maxCount is { } most && publishes >= most ? QueueAdd.CountFull : null;

    // An empty queue takes any publish, so one larger than the bound still goes out, alone.
    private bool Fits(long size) => bytes == 0 || bytes + size <= maxBytes;

    private void Append(Entry entry)
    {
        entries.Enqueue(entry);
        if (entry.CanDrop)
        {
            droppable.Enqueue(entry);
        }

        if (entry.Publish)
        {
            bytes += entry.Size;
            publishes++;
        }

        readable?.TrySetResult(true);
        readable = null;
    }

    private void SkipDropped()
    {
        while (entries.Count > 0 && entries.Peek().Dropped)
        {
            entries.Dequeue();
        }
    }

    private void WakeWaiters()
    {
        room?.TrySetResult(true);
        room = null;
        Monitor.PulseAll(gate);
    }

    private sealed class Entry
    {
        public Entry(T item, long size, bool publish, bool canDrop)
        {
            Item = item;
            Size = size;
            Publish = publish;
            CanDrop = canDrop;
        }

        public T Item { get; set; }

        public long Size { get; }

        public bool Publish { get; }

        public bool CanDrop { get; }

        public bool Dropped { get; set; }
    }
}

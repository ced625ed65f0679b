namespace RosSharp.RosBridgeProtocol.Fragments;

using System;
using System.Buffers;
using System.Collections.Generic;

/// <summary>
/// Puts <c>fragment</c> series back together: slices may arrive in any order, a series is
/// bounded in total size and in age, and only a few series may be open at once. Slices are kept
/// as the UTF-8 bytes of their text and joined into one pooled buffer, never as strings. The size
/// bound counts the bytes that arrived, over all open series together (as an unfragmented
/// message is bounded by its bytes), so neither one long series nor many unfinished ones can hold
/// more than it. rosbridge's slices are ASCII (Python's json.dumps escapes the rest), so there a
/// byte is a character.
/// Called only from the receive loop, so it needs no lock.
/// </summary>
public sealed class FragmentAssembler
{
    private const int MaxOpenSeries = 64;
    private const long MaxSlices = 1_000_000;
    private readonly Dictionary<string, Series> open = new(StringComparer.Ordinal);

    // Series refused for their size, by id, with their total: the rest of their slices are
    // swallowed, or they would open a partial series that the next series of that id (the real
    // bridges name every publish 0) would be mixed into.
    private readonly Dictionary<string, long> discarding = new(StringComparer.Ordinal);
    private readonly long maxBytes;
    private readonly TimeSpan maxAge;
    private readonly Func<DateTime> clock;
    private readonly Action<string>? dropped;
    private readonly bool inArrivalOrder;
    private long buffered;

    /// <summary>An assembler that holds at most <paramref name="maxBytes"/> of open series, each for at most <paramref name="maxAge"/>.</summary>
    /// <param name="maxBytes">The most bytes kept, over all open series.</param>
    /// <param name="maxAge">How long a series may stay incomplete.</param>
    /// <param name="clock">The time; the system clock unless set.</param>
    /// <param name="dropped">Told why, when an open series is dropped to make room or for its age.</param>
    /// <param name="inArrivalOrder">
    /// Whether slices must come in order, 0 first: rosbridge's defragmentation.py joins them in
    /// the order they arrive, so a bridge that stands in for it refuses any other order.
    /// </param>
    public FragmentAssembler(long maxBytes, TimeSpan maxAge, Func<DateTime>? clock = null, Action<string>? dropped = null, bool inArrivalOrder = false)
    {
        this.inArrivalOrder = inArrivalOrder;
        this.maxBytes = maxBytes;
        this.maxAge = maxAge;
        this.clock = clock ?? (() => DateTime.UtcNow);
        this.dropped = dropped;
    }

    /// <summary>How many series are incomplete now.</summary>
    public int OpenSeries => open.Count;

    /// <summary>The bytes held by open series.</summary>
    public long BufferedBytes => buffered;

    /// <summary>
    /// Adds one slice, the UTF-8 bytes of its text (kept, not copied); returns the whole message's
    /// UTF-8 when this slice completes its series, in an array rented from
    /// <see cref="ArrayPool{T}.Shared"/> that the caller returns there.
    /// </summary>
    /// <exception cref="FormatException">The slice is inconsistent; the message says how. Its series is dropped.</exception>
    public (byte[] Rented, int Length)? Add(string id, long num, long total, byte[] data)
    {
        DropExpired();
        if (total < 1 || total > Math.Min(maxBytes, MaxSlices))
        {
            Remove(id);
            throw new FormatException($"fragment '{id}' has total {total}, outside 1..{Math.Min(maxBytes, MaxSlices)}");
        }

        if (num < 0 || num >= total)
        {
            Remove(id);
            throw new FormatException($"fragment '{id}' has num {num}, outside 0..{total - 1}");
        }

        if (discarding.TryGetValue(id, out long discardedTotal))
        {
            if (num != 0 && total == discardedTotal)
            {
                return null;
            }

            discarding.Remove(id);
        }

        if (open.TryGetValue(id, out Series? series) && (series.Total != total || (num == 0 && series.Parts.ContainsKey(0))))
        {
            // A sender names series one after another by the same id; a new one began before this one ended.
            Drop(id, $"a new series of {total} slices began under its id");
            series = null;
        }

        if (series is null)
        {
            if (total == 1)
            {
                return Join(new[] { data }, data.Length);
            }

            if (open.Count >= MaxOpenSeries)
            {
                _ = DropOldest(except: null, "too many series are open");
            }

            series = new Series(total, clock());
            open[id] = series;
        }

        if (inArrivalOrder && num != series.Parts.Count)
        {
            Remove(id);
            throw new FormatException($"fragment '{id}' came as slice {num} where slice {series.Parts.Count} was due; rosbridge joins slices in the order they arrive");
        }

        if (series.Parts.ContainsKey(num))
        {
            return null; // A repeated slice adds nothing.
        }

        // An empty slice counts as one byte, so a series of empty slices is bounded too.
        long cost = Math.Max(data.Length, 1);
        if (series.Bytes + cost > maxBytes)
        {
            Remove(id);
            if (discarding.Count >= MaxOpenSeries)
            {
                discarding.Clear();
            }

            discarding[id] = total;
            throw new FormatException($"fragment '{id}' exceeds the maximum message size of {maxBytes} bytes");
        }

        // Room for this slice is made by dropping older unfinished series, never the one it belongs to.
        // This series fits on its own (checked above), so dropping the others always makes room.
        while (buffered + cost > maxBytes && DropOldest(except: id, "the fragments buffered reached the maximum message size"))
        {
            // Each turn drops one.
        }

        series.Parts[num] = data;
        series.Bytes += cost;
        series.Length += data.Length;
        buffered += cost;

        if (series.Parts.Count < series.Total)
        {
            return null;
        }

        Remove(id);
        var slices = new byte[series.Total][];
        for (long slice = 0; slice < series.Total; slice++)
        {
            slices[slice] = series.Parts[slice];
        }

        return Join(slices, series.Length);
    }

    /// <summary>The slices one after another, in one rented array: the one copy joining needs.</summary>
    private static (byte[] Rented, int Length) Join(byte[][] slices, long length)
    {
        // The bound (at most maxBytes, itself an int-sized message limit) keeps this within an array.
        byte[] whole = ArrayPool<byte>.Shared.Rent((int)length);
        int at = 0;
        foreach (byte[] slice in slices)
        {
            slice.CopyTo(whole, at);
            at += slice.Length;
        }

        return (whole, at);
    }

    private void DropExpired()
    {
        if (open.Count == 0)
        {
            return;
        }

        DateTime now = clock();
        List<string>? expired = null;
        foreach (KeyValuePair<string, Series> entry in open)
        {
            if (now - entry.Value.Started > maxAge)
            {
                (expired ??= new List<string>()).Add(entry.Key);
            }
        }

        expired?.ForEach(id => Drop(id, $"it was still incomplete after {maxAge.TotalSeconds:0.###} s"));
    }

    /// <returns>Whether a series was dropped.</returns>
    private bool DropOldest(string? except, string why)
    {
        string? oldest = null;
        DateTime started = DateTime.MaxValue;
        foreach (KeyValuePair<string, Series> entry in open)
        {
            if (entry.Value.Started < started && entry.Key != except)
            {
                started = entry.Value.Started;
                oldest = entry.Key;
            }
        }

        if (oldest is null)
        {
            return false;
        }

        Drop(oldest, why);
        return true;
    }

    private void Drop(string id, string why)
    {
        Series series = open[id];
        Remove(id);
        dropped?.Invoke($"Dropped the fragment series '{id}' with {series.Parts.Count} of {series.Total} slices: {why}.");
    }

    private void Remove(string id)
    {
        if (open.Remove(id, out Series? series))
        {
            buffered -= series.Bytes;
        }
    }

    private sealed class Series
    {
        public Series(long total, DateTime started)
        {
            Total = total;
            Started = started;
        }

        public long Total { get; }

        // Keyed by num and filled as slices arrive, so memory follows what arrived, not what a total claims.
        public Dictionary<long, byte[]> Parts { get; } = new();

        public DateTime Started { get; }

        /// <summary>What the slices count against the bound (an empty one as one byte).</summary>
        public long Bytes { get; set; }

        /// <summary>The bytes of the slices themselves.</summary>
        public long Length { get; set; }
    }
}

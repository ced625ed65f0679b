namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Collections.Generic;
using System.Text;

/// <summary>
/// Puts <c>fragment</c> series back together: slices may arrive in any order, a series is
/// bounded in total size and in age, and only a few series may be open at once. The size bound
/// counts the characters that arrived, over all open series together, so neither one long series
/// nor many unfinished ones can hold more than it.
/// Called only from the receive loop, so it needs no lock.
/// </summary>
internal sealed class FragmentAssembler
{
    private const int MaxOpenSeries = 64;
    private const long MaxSlices = 1_000_000;
    private readonly Dictionary<string, Series> open = new(StringComparer.Ordinal);

    // Series refused for their size, by id, with their total: the rest of their slices are
    // swallowed, or they would open a partial series that the next series of that id (the real
    // bridges name every publish 0) would be mixed into.
    private readonly Dictionary<string, long> discarding = new(StringComparer.Ordinal);
    private readonly long maxChars;
    private readonly TimeSpan maxAge;
    private readonly Func<DateTime> clock;
    private readonly Action<string>? dropped;
    private readonly bool inArrivalOrder;
    private long buffered;

    /// <param name="maxChars">The most characters kept, over all open series.</param>
    /// <param name="maxAge">How long a series may stay incomplete.</param>
    /// <param name="clock">The time; the system clock unless set.</param>
    /// <param name="dropped">Told why, when an open series is dropped to make room or for its age.</param>
    /// <param name="inArrivalOrder">
    /// Whether slices must come in order, 0 first: rosbridge's defragmentation.py joins them in
    /// the order they arrive, so a bridge that stands in for it refuses any other order.
    /// </param>
    public FragmentAssembler(long maxChars, TimeSpan maxAge, Func<DateTime>? clock = null, Action<string>? dropped = null, bool inArrivalOrder = false)
    {
        this.inArrivalOrder = inArrivalOrder;
        this.maxChars = maxChars;
        this.maxAge = maxAge;
        this.clock = clock ?? (() => DateTime.UtcNow);
        this.dropped = dropped;
    }

    public int OpenSeries => open.Count;

    /// <summary>The characters held by open series.</summary>
    public long BufferedChars => buffered;

    /// <summary>Adds one slice; returns the whole text when this slice completes its series.</summary>
    /// <exception cref="FormatException">The slice is inconsistent; the message says how. Its series is dropped.</exception>
    public string? Add(string id, long num, long total, string data)
    {
        DropExpired();
        if (total < 1 || total > Math.Min(maxChars, MaxSlices))
        {
            Remove(id);
            throw new FormatException($"fragment '{id}' has total {total}, outside 1..{Math.Min(maxChars, MaxSlices)}");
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
                return data;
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

        // An empty slice counts as one character, so a series of empty slices is bounded too.
        long cost = Math.Max(data.Length, 1);
        if (series.Chars + cost > maxChars)
        {
            Remove(id);
            if (discarding.Count >= MaxOpenSeries)
            {
                discarding.Clear();
            }

            discarding[id] = total;
            throw new FormatException($"fragment '{id}' exceeds the maximum message size of {maxChars} characters");
        }

        // Room for this slice is made by dropping older unfinished series, never the one it belongs to.
        // This series fits on its own (checked above), so dropping the others always makes room.
        while (buffered + cost > maxChars && DropOldest(except: id, "the fragments buffered reached the maximum message size"))
        {
            // Each turn drops one.
        }

        series.Parts[num] = data;
        series.Chars += cost;
        buffered += cost;

        if (series.Parts.Count < series.Total)
        {
            return null;
        }

        Remove(id);
        var whole = new StringBuilder((int)series.Chars);
        for (long slice = 0; slice < series.Total; slice++)
        {
            whole.Append(series.Parts[slice]);
        }

        return whole.ToString();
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
            buffered -= series.Chars;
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
        public Dictionary<long, string> Parts { get; } = new();

        public DateTime Started { get; }

        public long Chars { get; set; }
    }
}

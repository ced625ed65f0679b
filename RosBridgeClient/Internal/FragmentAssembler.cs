namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Collections.Generic;
using System.Text;

/// <summary>
/// Puts <c>fragment</c> series back together: slices may arrive in any order, a series is
/// bounded in total size and in age, and only a few series may be open at once.
/// Called only from the receive loop, so it needs no lock.
/// </summary>
internal sealed class FragmentAssembler
{
    private const int MaxOpenSeries = 64;
    private const long MaxSlices = 1_000_000;
    private readonly Dictionary<string, Series> open = new(StringComparer.Ordinal);
    private readonly long maxChars;
    private readonly TimeSpan maxAge;
    private readonly Func<DateTime> clock;

    public FragmentAssembler(long maxChars, TimeSpan maxAge, Func<DateTime>? clock = null)
    {
        this.maxChars = maxChars;
        this.maxAge = maxAge;
        this.clock = clock ?? (() => DateTime.UtcNow);
    }

    public int OpenSeries => open.Count;

    /// <summary>Adds one slice; returns the whole text when this slice completes its series.</summary>
    /// <exception cref="FormatException">The slice is inconsistent; the message says how. Its series is dropped.</exception>
    public string? Add(string id, long num, long total, string data)
    {
        DropExpired();
        if (total < 1 || total > Math.Min(maxChars, MaxSlices))
        {
            open.Remove(id);
            throw new FormatException($"fragment '{id}' has total {total}, outside 1..{Math.Min(maxChars, MaxSlices)}");
        }

        if (num < 0 || num >= total)
        {
            open.Remove(id);
            throw new FormatException($"fragment '{id}' has num {num}, outside 0..{total - 1}");
        }

        if (!open.TryGetValue(id, out Series? series))
        {
            if (total == 1)
            {
                return data;
            }

            if (open.Count >= MaxOpenSeries)
            {
                DropOldest();
            }

            series = new Series((int)total, clock());
            open[id] = series;
        }
        else if (series.Parts.Length != total)
        {
            open.Remove(id);
            throw new FormatException($"fragment '{id}' changed its total from {series.Parts.Length} to {total}");
        }

        if (series.Parts[num] is not null)
        {
            return null; // A repeated slice adds nothing.
        }

        series.Parts[num] = data;
        series.Received++;
        series.Chars += data.Length;
        if (series.Chars > maxChars)
        {
            open.Remove(id);
            throw new FormatException($"fragment '{id}' exceeds the maximum message size of {maxChars} characters");
        }

        if (series.Received < series.Parts.Length)
        {
            return null;
        }

        open.Remove(id);
        var whole = new StringBuilder((int)series.Chars);
        foreach (string? part in series.Parts)
        {
            whole.Append(part);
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

        expired?.ForEach(id => open.Remove(id));
    }

    private void DropOldest()
    {
        string? oldest = null;
        DateTime started = DateTime.MaxValue;
        foreach (KeyValuePair<string, Series> entry in open)
        {
            if (entry.Value.Started < started)
            {
                started = entry.Value.Started;
                oldest = entry.Key;
            }
        }

        if (oldest is not null)
        {
            open.Remove(oldest);
        }
    }

    private sealed class Series
    {
        public Series(int total, DateTime started)
        {
            Parts = new string?[total];
            Started = started;
        }

        public string?[] Parts { get; }

        public DateTime Started { get; }

        public int Received { get; set; }

        public long Chars { get; set; }
    }
}

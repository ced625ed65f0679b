namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Threading;

/// <summary>
/// The envelopes that set something up on the bridge (advertisements, subscriptions, advertised
/// services and actions), kept by key so a new connection can send them again, in the order
/// they were first sent, before any other traffic.
/// </summary>
internal sealed class Announcements
{
    private readonly ConcurrentDictionary<string, Entry> entries = new(StringComparer.Ordinal);
    private long order;

    /// <summary>Keeps <paramref name="bytes"/> under <paramref name="key"/>; one kept there already keeps its place no longer, as it was sent again now.</summary>
    public void Keep(string key, byte[] bytes) => entries[key] = new Entry(Interlocked.Increment(ref order), bytes);

    /// <summary>Forgets what was kept under <paramref name="key"/>.</summary>
    public void Withdraw(string key) => entries.TryRemove(key, out _);

    /// <summary>What is kept now, oldest first.</summary>
    public IReadOnlyList<byte[]> InOrder() => entries.Values.OrderBy(e => e.Order).Select(e => e.Bytes).ToArray();

    private sealed class Entry
    {
        public Entry(long order, byte[] bytes)
        {
            Order = order;
            Bytes = bytes;
        }

        public long Order { get; }

        public byte[] Bytes { get; }
    }
}

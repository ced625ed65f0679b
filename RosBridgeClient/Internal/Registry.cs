namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Collections.Concurrent;
using System.Diagnostics.CodeAnalysis;

/// <summary>
/// What a socket keeps by name or id for one kind of operation (pending service calls, offered
/// services, goals sent, offered actions): any thread may add, look up and remove at once.
/// </summary>
/// <typeparam name="T">The entry.</typeparam>
internal sealed class Registry<T>
    where T : class
{
    private readonly ConcurrentDictionary<string, T> entries = new(StringComparer.Ordinal);

    /// <summary>How many entries there are now.</summary>
    public int Count => entries.Count;

    /// <summary>Keeps <paramref name="entry"/> under <paramref name="key"/>, replacing any there.</summary>
    public void Set(string key, T entry) => entries[key] = entry;

    /// <summary>Keeps <paramref name="entry"/> under <paramref name="key"/> unless that key is taken.</summary>
    public bool TryAdd(string key, T entry) => entries.TryAdd(key, entry);

    public bool Contains(string key) => entries.ContainsKey(key);

    /// <summary>The entry under <paramref name="key"/>; <c>false</c> for a <c>null</c> or unknown key.</summary>
    public bool TryGet(string? key, [NotNullWhen(true)] out T? entry)
    {
        entry = null;
        return key is not null && entries.TryGetValue(key, out entry);
    }

    /// <summary>Removes and returns the entry under <paramref name="key"/>; <c>false</c> for a <c>null</c> or unknown key.</summary>
    public bool TryRemove(string? key, [NotNullWhen(true)] out T? entry)
    {
        entry = null;
        return key is not null && entries.TryRemove(key, out entry);
    }

    public void Remove(string key) => entries.TryRemove(key, out _);

    /// <summary>
    /// Removes every entry and hands each to <paramref name="end"/>, once: an entry someone else
    /// removed meanwhile (a response that just arrived) is theirs to finish.
    /// </summary>
    public void RemoveAll(Action<T> end)
    {
        foreach (string key in entries.Keys)
        {
            if (entries.TryRemove(key, out T? entry))
            {
                end(entry);
            }
        }
    }
}

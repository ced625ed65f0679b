namespace RosSharp.Tests.Interop;

using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using RosSharp.Tests.Bridge;

/// <summary>Reading the events a <see cref="NodePeer"/> printed.</summary>
internal static class PeerEvents
{
    /// <summary>The event's name (its <c>event</c> field).</summary>
    public static string? Kind(this JsonElement e) => e.Str("event");

    /// <summary>The events named <paramref name="kind"/>, in order.</summary>
    public static IEnumerable<JsonElement> OfKind(this IEnumerable<JsonElement> events, string kind) => events.Where(e => e.Kind() == kind);

    /// <summary>The field at <paramref name="path"/> (each step a property name).</summary>
    public static JsonElement At(this JsonElement e, params string[] path) => path.Aggregate(e, (at, name) => at.GetProperty(name));

    /// <summary>The array of integers at <paramref name="path"/>.</summary>
    public static int[] Ints(this JsonElement e, params string[] path) => e.At(path).EnumerateArray().Select(n => n.GetInt32()).ToArray();
}

namespace RosSharp.Tests.Support;

using System;

/// <summary>Topic, service and action names that no other test uses, so tests can share nothing by accident.</summary>
public static class UniqueName
{
    /// <summary><paramref name="prefix"/> followed by a fresh suffix, for example <c>/chatter_3f2a…</c>.</summary>
    public static string For(string prefix) => $"{prefix}_{Guid.NewGuid():N}";
}

namespace RosSharp.Tests.Bridge;

using System;

/// <summary>Topic, service and action names no other test uses.</summary>
internal static class Names
{
    public static string Unique(string prefix) => $"{prefix}_{Guid.NewGuid():N}";
}

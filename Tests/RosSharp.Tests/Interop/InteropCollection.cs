namespace RosSharp.Tests.Interop;

using Xunit;

/// <summary>
/// The interop test classes run one test at a time: each starts Node.js processes, and a handful
/// of those starting at once on a small machine slows every one of them down.
/// </summary>
[CollectionDefinition(Name)]
public sealed class InteropCollection
{
    public const string Name = "roslibjs peers";
}

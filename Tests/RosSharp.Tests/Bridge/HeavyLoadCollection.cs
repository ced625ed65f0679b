namespace RosSharp.Tests.Bridge;

using Xunit;

/// <summary>
/// Tests that flood the machine (100,000 messages) run alone: on a small machine they would
/// starve the time-bounded tests running beside them, and the heap they measure would include
/// the other tests' allocations.
/// </summary>
[CollectionDefinition(Name, DisableParallelization = true)]
public sealed class HeavyLoadCollection
{
    public const string Name = "Heavy load";
}

namespace RosSharp.Tests.Benchmarks;

using Xunit;

/// <summary>Runs <see cref="QuickBenchmarkTests"/> on its own, not beside other test classes.</summary>
[CollectionDefinition(QuickBenchmarkTests.Name, DisableParallelization = true)]
public sealed class QuickBenchmarkCollection
{
}

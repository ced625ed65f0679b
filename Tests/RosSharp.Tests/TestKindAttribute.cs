namespace RosSharp.Tests;

using System;
using Xunit.Sdk;

/// <summary>
/// The <see cref="Kind"/> of every test in a class, reported to the runner as the trait
/// <c>Kind</c>, so that <c>dotnet test --filter Kind=Unit</c> runs one lane alone.
/// </summary>
[TraitDiscoverer("RosSharp.Tests.TestKindDiscoverer", "RosSharp.Tests")]
[AttributeUsage(AttributeTargets.Class, AllowMultiple = false)]
public sealed class TestKindAttribute : Attribute, ITraitAttribute
{
    /// <summary>Marks the class's tests as being of <paramref name="kind"/>.</summary>
    public TestKindAttribute(Kind kind)
    {
        Kind = kind;
    }

    /// <summary>The kind of the class's tests.</summary>
    public Kind Kind { get; }
}

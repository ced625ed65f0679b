namespace RosSharp.Tests.MessageGeneration;

using System.Collections.Generic;
using System.Diagnostics.CodeAnalysis;
using Microsoft.CodeAnalysis.Diagnostics;

/// <summary>Keys and values as MSBuild writes them into the compiler's editorconfig (<c>build_property.X</c>, <c>build_metadata.AdditionalFiles.X</c>).</summary>
internal sealed class TestAnalyzerConfigOptions : AnalyzerConfigOptions
{
    private readonly Dictionary<string, string> values;

    public TestAnalyzerConfigOptions(Dictionary<string, string> values)
    {
        this.values = values;
    }

    public static TestAnalyzerConfigOptions Empty { get; } = new(new Dictionary<string, string>());

    public override bool TryGetValue(string key, [NotNullWhen(true)] out string? value) => values.TryGetValue(key, out value);
}

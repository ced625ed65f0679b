namespace RosSharp.Tests.MessageGeneration;

using System.Collections.Generic;
using System.Linq;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.Diagnostics;

/// <summary>The project's properties and each additional file's metadata, as a build would give them to a generator.</summary>
internal sealed class TestAnalyzerConfigOptionsProvider : AnalyzerConfigOptionsProvider
{
    private readonly Dictionary<string, TestAnalyzerConfigOptions> files;

    /// <param name="properties">Build properties by name (<c>RosDialect</c>).</param>
    /// <param name="metadata">Per file path, its item metadata by name (<c>RosPackage</c>).</param>
    public TestAnalyzerConfigOptionsProvider(Dictionary<string, string> properties, Dictionary<string, Dictionary<string, string>> metadata)
    {
        GlobalOptions = new TestAnalyzerConfigOptions(properties.ToDictionary(pair => "build_property." + pair.Key, pair => pair.Value));
        files = metadata.ToDictionary(
            pair => pair.Key,
            pair => new TestAnalyzerConfigOptions(pair.Value.ToDictionary(item => "build_metadata.AdditionalFiles." + item.Key, item => item.Value)));
    }

    public override AnalyzerConfigOptions GlobalOptions { get; }

    public override AnalyzerConfigOptions GetOptions(SyntaxTree tree) => TestAnalyzerConfigOptions.Empty;

    public override AnalyzerConfigOptions GetOptions(AdditionalText textFile) =>
        files.TryGetValue(textFile.Path, out TestAnalyzerConfigOptions? options) ? options : TestAnalyzerConfigOptions.Empty;
}

namespace RosSharp.Tests.MessageGeneration;

using System.Threading;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.Text;

/// <summary>An <c>AdditionalFiles</c> item as the compiler hands it to a generator: a path and its text.</summary>
internal sealed class TestAdditionalText : AdditionalText
{
    private readonly SourceText text;

    public TestAdditionalText(string path, string text)
    {
        Path = path;
        this.text = SourceText.From(text);
    }

    public override string Path { get; }

    public override SourceText GetText(CancellationToken cancellationToken = default) => text;
}

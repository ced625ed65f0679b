namespace RosSharp.MessageGeneration.SourceGenerator.Internal;

/// <summary>One emitted class: the hint name it is added under and its text.</summary>
internal sealed record GeneratedSource(string HintName, string Text);

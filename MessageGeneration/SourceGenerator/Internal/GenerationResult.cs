namespace RosSharp.MessageGeneration.SourceGenerator.Internal;

/// <summary>What one definition file gives: its classes, or the problem that stops it (then no class at all).</summary>
/// <param name="Path">The definition's path.</param>
/// <param name="Sources">The emitted classes; empty when <paramref name="Problem"/> is set.</param>
/// <param name="Problem">Why nothing was emitted, or <c>null</c>.</param>
internal sealed record GenerationResult(string Path, EquatableArray<GeneratedSource> Sources, Problem? Problem);

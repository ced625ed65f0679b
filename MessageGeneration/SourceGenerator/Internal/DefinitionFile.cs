namespace RosSharp.MessageGeneration.SourceGenerator.Internal;

/// <summary>One definition file as the project gives it: its path, text and metadata, all compared by value.</summary>
/// <param name="Path">The file's full path, as the compiler has it.</param>
/// <param name="Text">The file's content, or <c>null</c> when it could not be read.</param>
/// <param name="Dialect">The file's <c>RosDialect</c> metadata, else the project's <c>RosDialect</c> property; <c>null</c> when neither is set.</param>
/// <param name="Package">The file's <c>RosPackage</c> metadata; <c>null</c> when not set.</param>
internal sealed record DefinitionFile(string Path, string? Text, string? Dialect, string? Package);

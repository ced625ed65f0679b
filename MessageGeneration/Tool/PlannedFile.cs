namespace RosSharp.MessageGeneration.Tool;

/// <summary>A C# file to write: where under the output folder, and its text.</summary>
/// <param name="RelativePath">Under the output folder: <c>&lt;Package&gt;/&lt;msg|srv|action&gt;/&lt;Class&gt;.cs</c>.</param>
/// <param name="Text">The C# source.</param>
internal sealed record PlannedFile(string RelativePath, string Text);

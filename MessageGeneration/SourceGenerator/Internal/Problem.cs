namespace RosSharp.MessageGeneration.SourceGenerator.Internal;

using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.Text;

/// <summary>
/// A diagnostic to report, kept as values: a <see cref="Diagnostic"/> holds a <see cref="Location"/>,
/// which the incremental pipeline cannot compare, so a cached step would always look changed.
/// </summary>
internal sealed record Problem(DiagnosticDescriptor Descriptor, string Path, TextSpan Span, LinePositionSpan Lines, string Argument)
{
    public Diagnostic ToDiagnostic() => Diagnostic.Create(Descriptor, Location.Create(Path, Span, Lines), Argument);
}

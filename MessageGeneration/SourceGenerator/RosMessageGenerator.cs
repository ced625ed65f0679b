namespace RosSharp.MessageGeneration.SourceGenerator;

using System;
using System.Collections.Generic;
using System.Collections.Immutable;
using System.Linq;
using System.Threading;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.Diagnostics;
using Microsoft.CodeAnalysis.Text;
using RosSharp.MessageGeneration.SourceGenerator.Internal;

/// <summary>
/// Emits RosSharp message classes for the project's ROS definitions: every <c>AdditionalFiles</c>
/// item ending in <c>.msg</c>, <c>.srv</c> or <c>.action</c>, read in its <c>RosDialect</c>
/// (item metadata, else the project property) as a part of its <c>RosPackage</c> (item metadata,
/// else the folder above its <c>msg/</c>, <c>srv/</c> or <c>action/</c> folder). A definition
/// that cannot be read is an error at its file and line, and gives no class.
/// </summary>
[Generator(LanguageNames.CSharp)]
public sealed class RosMessageGenerator : IIncrementalGenerator
{
    /// <summary>The tracking name of the step that reads each definition file with its metadata.</summary>
    public const string ReadStep = "ReadDefinition";

    /// <summary>The tracking name of the step that parses and emits each definition.</summary>
    public const string GenerateStep = "GenerateClasses";

    private const string MetadataPrefix = "build_metadata.AdditionalFiles.";

    /// <inheritdoc/>
    public void Initialize(IncrementalGeneratorInitializationContext context)
    {
        // Each file is read and generated on its own, so an edit re-runs the parser for that file only;
        // the step outputs compare by value, so an unchanged file's classes are taken from the cache.
        IncrementalValueProvider<ProjectSettings> settings = context.AnalyzerConfigOptionsProvider
            .Select(static (options, _) => ProjectSettings.Read(options.GlobalOptions));
        IncrementalValuesProvider<GenerationResult> results = context.AdditionalTextsProvider
            .Where(static text => IsDefinition(text.Path))
            .Combine(context.AnalyzerConfigOptionsProvider)
            .Select(static (pair, cancellation) => Read(pair.Left, pair.Right, cancellation))
            .WithTrackingName(ReadStep)
            .Combine(settings)
            .Select(static (pair, cancellation) => Generate(pair.Left, pair.Right, cancellation))
            .WithTrackingName(GenerateStep);

        // Added together: two definitions of one class are a diagnostic, not AddSource's exception.
        context.RegisterSourceOutput(results.Collect().Combine(settings), static (output, all) => AddSources(output, all.Left, all.Right));
    }

    private static bool IsDefinition(string path) =>
        path.EndsWith(".msg", StringComparison.OrdinalIgnoreCase)
        || path.EndsWith(".srv", StringComparison.OrdinalIgnoreCase)
        || path.EndsWith(".action", StringComparison.OrdinalIgnoreCase);

    private static DefinitionFile Read(AdditionalText text, AnalyzerConfigOptionsProvider options, CancellationToken cancellation)
    {
        AnalyzerConfigOptions item = options.GetOptions(text);
        string? dialect = Value(item, MetadataPrefix + "RosDialect") ?? Value(options.GlobalOptions, "build_property.RosDialect");
        return new DefinitionFile(text.Path, text.GetText(cancellation)?.ToString(), dialect, Value(item, MetadataPrefix + "RosPackage"));
    }

    // MSBuild writes a metadata or property that is not set as an empty value.
    private static string? Value(AnalyzerConfigOptions options, string key) =>
        options.TryGetValue(key, out string? value) && !string.IsNullOrWhiteSpace(value) ? value.Trim() : null;

    private static GenerationResult Generate(DefinitionFile file, ProjectSettings settings, CancellationToken cancellation)
    {
        cancellation.ThrowIfCancellationRequested();
        SourceText text = SourceText.From(file.Text ?? "");
        GenerationResult Fail(DiagnosticDescriptor descriptor, string argument, int line = 1) =>
            new(file.Path, EquatableArray<GeneratedSource>.Empty, LineProblem(descriptor, file.Path, text, line, argument));

        if (file.Text is null)
        {
            return Fail(Diagnostics.InvalidDefinition, $"'{file.Path}' could not be read");
        }

        RosDialect dialect;
        switch (file.Dialect?.ToUpperInvariant())
        {
            case null:
                return Fail(Diagnostics.NoDialect, System.IO.Path.GetFileName(file.Path));
            case "ROS1":
                dialect = RosDialect.Ros1;
                break;
            case "ROS2":
                dialect = RosDialect.Ros2;
                break;
            default:
                return Fail(Diagnostics.UnknownDialect, file.Dialect);
        }

        string? package = file.Package ?? PackageOfFolder(file.Path);
        if (package is null)
        {
            return Fail(Diagnostics.NoPackage, $"No ROS package for '{file.Path}': give the item RosPackage=\"my_msgs\", or put the file in <package>/msg, srv or action");
        }

        try
        {
            InterfaceDefinition definition = InterfaceParser.Parse(package, file.Path, file.Text, dialect);
            ImmutableArray<GeneratedSource> sources = CSharpEmitter.Emit(definition, settings.Options())
                .Select(emitted => new GeneratedSource($"{emitted.Namespace}.{emitted.ClassName}.g.cs", emitted.Text))
                .ToImmutableArray();
            return new GenerationResult(file.Path, new EquatableArray<GeneratedSource>(sources), null);
        }
        catch (MessageDefinitionException e)
        {
            return Fail(Diagnostics.InvalidDefinition, e.Problem, e.Line);
        }
        catch (ArgumentException e) when (e.ParamName == "packageName")
        {
            return Fail(Diagnostics.NoPackage, $"'{package}' is not a ROS package name (a letter, then letters, digits and '_')");
        }
    }

    /// <summary>ROS's layout: <c>&lt;package&gt;/msg/X.msg</c>, <c>…/srv/X.srv</c>, <c>…/action/X.action</c>.</summary>
    private static string? PackageOfFolder(string path)
    {
        string[] parts = path.Replace('\\', '/').Split('/');
        return parts.Length >= 3 && parts[parts.Length - 2] is "msg" or "srv" or "action" && parts[parts.Length - 3].Length > 0
            ? parts[parts.Length - 3]
            : null;
    }

    /// <summary>A problem on a 1-based line of the file, spanning that line's text (the file's start when it has no such line).</summary>
    private static Problem LineProblem(DiagnosticDescriptor descriptor, string path, SourceText text, int line, string argument)
    {
        if (line < 1 || line > text.Lines.Count)
        {
            return new Problem(descriptor, path, new TextSpan(0, 0), new LinePositionSpan(LinePosition.Zero, LinePosition.Zero), argument);
        }

        TextLine textLine = text.Lines[line - 1];
        return new Problem(descriptor, path, textLine.Span, text.Lines.GetLinePositionSpan(textLine.Span), argument);
    }

    private static void AddSources(SourceProductionContext output, ImmutableArray<GenerationResult> results, ProjectSettings settings)
    {
        if (settings.Invalid is not null)
        {
            output.ReportDiagnostic(Diagnostic.Create(Diagnostics.InvalidNamespaces, Location.None, settings.Invalid));
        }

        var owners = new Dictionary<string, string>(StringComparer.OrdinalIgnoreCase);
        foreach (GenerationResult result in results)
        {
            if (result.Problem is { } problem)
            {
                output.ReportDiagnostic(problem.ToDiagnostic());
                continue;
            }

            // A later definition of a class already emitted gives nothing, as an invalid one does.
            GeneratedSource? taken = result.Sources.FirstOrDefault(source => owners.ContainsKey(source.HintName));
            if (taken is not null)
            {
                string className = taken.HintName.Substring(0, taken.HintName.Length - ".g.cs".Length);
                string message = $"'{result.Path}' emits the class {className}, which '{owners[taken.HintName]}' emits already";
                output.ReportDiagnostic(new Problem(Diagnostics.DuplicateClass, result.Path, new TextSpan(0, 0), default, message).ToDiagnostic());
                continue;
            }

            foreach (GeneratedSource source in result.Sources)
            {
                owners.Add(source.HintName, result.Path);
                output.AddSource(source.HintName, source.Text);
            }
        }
    }
}

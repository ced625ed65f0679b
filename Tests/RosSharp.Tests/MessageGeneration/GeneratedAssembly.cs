namespace RosSharp.Tests.MessageGeneration;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using RosSharp.MessageGeneration;
using Xunit;

/// <summary>Compiles emitted files with Roslyn against the assemblies this test runs with, RosSharp's included, and loads the result.</summary>
internal static class GeneratedAssembly
{
    // The emitted classes of the Fibonacci actions have the full names of the hand-written ones in
    // RosSharp.MessageTypes; the compilation's own win (CS0436), which is what replacing them means.
    private static readonly string[] Expected = { "CS0436" };

    private static readonly Lazy<MetadataReference[]> References = new(() =>
        ((string)AppContext.GetData("TRUSTED_PLATFORM_ASSEMBLIES")!)
            .Split(Path.PathSeparator)
            .Where(path => path.Length > 0)
            .Select(path => (MetadataReference)MetadataReference.CreateFromFile(path))
            .ToArray());

    /// <summary>Parses and emits each definition, compiles all of it into one assembly and loads it; fails on any error or warning.</summary>
    public static Assembly Compile(string name, params InterfaceDefinition[] definitions) =>
        Compile(name, CSharpEmitterOptions.Default, definitions);

    /// <summary>As <see cref="Compile(string, InterfaceDefinition[])"/>, with the emitter's options given.</summary>
    public static Assembly Compile(string name, CSharpEmitterOptions options, params InterfaceDefinition[] definitions) =>
        Compile(name, definitions.SelectMany(definition => CSharpEmitter.Emit(definition, options)));

    /// <summary>Compiles <paramref name="files"/> into one assembly and loads it; fails on any error or warning.</summary>
    public static Assembly Compile(string name, IEnumerable<GeneratedFile> files) =>
        Compile(name, files.Select(file => CSharpSyntaxTree.ParseText(file.Text, ParseOptions, path: file.Namespace + "/" + file.FileName)));

    /// <summary>C# 10, the oldest that reads file-scoped namespaces: what the emitted code asks of a consumer.</summary>
    public static CSharpParseOptions ParseOptions { get; } = new(LanguageVersion.CSharp10);

    /// <summary>A compilation of <paramref name="trees"/> against the assemblies this test runs with.</summary>
    public static CSharpCompilation Compilation(string name, IEnumerable<SyntaxTree> trees) =>
        CSharpCompilation.Create(
            name + "." + Guid.NewGuid().ToString("N"),
            trees,
            References.Value,
            new CSharpCompilationOptions(OutputKind.DynamicallyLinkedLibrary, nullableContextOptions: NullableContextOptions.Enable));

    /// <summary>Compiles <paramref name="trees"/> into one assembly and loads it; fails on any error or warning.</summary>
    public static Assembly Compile(string name, IEnumerable<SyntaxTree> trees)
    {
        CSharpCompilation compilation = Compilation(name, trees);
        using var image = new MemoryStream();
        Microsoft.CodeAnalysis.Emit.EmitResult result = compilation.Emit(image);
        Diagnostic[] problems = result.Diagnostics
            .Where(diagnostic => diagnostic.Severity >= DiagnosticSeverity.Warning && !Expected.Contains(diagnostic.Id))
            .ToArray();
        Assert.True(result.Success && problems.Length == 0, "The emitted code does not compile cleanly:\n" + string.Join("\n", problems.Select(problem => problem.ToString())));
        return Assembly.Load(image.ToArray());
    }
}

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

/// <summary>Compiles emitted files with Roslyn against the assemblies this test runs with, RosSharp's of one dialect, and loads the result.</summary>
internal static class GeneratedAssembly
{
    // Emitted classes may have the full names of classes in RosSharp.MessageTypes.Ros1/Ros2 (the
    // vendored definitions are theirs); the compilation's own win (CS0436), which is what replacing them means.
    private static readonly string[] Expected = { "CS0436" };

    private static readonly Lazy<string[]> Platform = new(() =>
        ((string)AppContext.GetData("TRUSTED_PLATFORM_ASSEMBLIES")!)
            .Split(Path.PathSeparator)
            .Where(path => path.Length > 0)
            .ToArray());

    private static readonly Dictionary<RosDialect, MetadataReference[]> References = new[] { RosDialect.Ros1, RosDialect.Ros2 }
        .ToDictionary(dialect => dialect, dialect =>
        {
            // A program of one dialect: both dialects' messages share ROS#'s namespaces, so the other's are left out.
            string other = dialect == RosDialect.Ros1 ? ".Ros2.dll" : ".Ros1.dll";
            return Platform.Value
                .Where(path => !(Path.GetFileName(path).StartsWith("RosSharp.", StringComparison.Ordinal) && path.EndsWith(other, StringComparison.Ordinal)))
                .Select(path => (MetadataReference)MetadataReference.CreateFromFile(path))
                .ToArray();
        });

    /// <summary>Parses and emits each definition, compiles all of it into one assembly and loads it; fails on any error or warning.</summary>
    public static Assembly Compile(string name, params InterfaceDefinition[] definitions) =>
        Compile(name, CSharpEmitterOptions.Default, definitions);

    /// <summary>As <see cref="Compile(string, InterfaceDefinition[])"/>, with the emitter's options given.</summary>
    public static Assembly Compile(string name, CSharpEmitterOptions options, params InterfaceDefinition[] definitions) =>
        Compile(name, DialectOf(definitions), definitions.SelectMany(definition => CSharpEmitter.Emit(definition, options)));

    /// <summary>Compiles <paramref name="files"/> of <paramref name="dialect"/> into one assembly and loads it; fails on any error or warning.</summary>
    public static Assembly Compile(string name, RosDialect dialect, IEnumerable<GeneratedFile> files) =>
        Compile(name, dialect, files.Select(file => CSharpSyntaxTree.ParseText(file.Text, ParseOptions, path: file.Namespace + "/" + file.FileName)));

    /// <summary>The one dialect of <paramref name="definitions"/>; ROS 2 when they mix (then only ROS 2's standard messages are there).</summary>
    private static RosDialect DialectOf(IEnumerable<InterfaceDefinition> definitions) =>
        definitions.All(definition => definition.Dialect == RosDialect.Ros1) ? RosDialect.Ros1 : RosDialect.Ros2;

    /// <summary>C# 10, the oldest that reads file-scoped namespaces: what the emitted code asks of a consumer.</summary>
    public static CSharpParseOptions ParseOptions { get; } = new(LanguageVersion.CSharp10);

    /// <summary>A compilation of <paramref name="trees"/> against the assemblies this test runs with, those of <paramref name="dialect"/>'s messages.</summary>
    public static CSharpCompilation Compilation(string name, RosDialect dialect, IEnumerable<SyntaxTree> trees) =>
        CSharpCompilation.Create(
            name + "." + Guid.NewGuid().ToString("N"),
            trees,
            References[dialect],
            new CSharpCompilationOptions(OutputKind.DynamicallyLinkedLibrary, nullableContextOptions: NullableContextOptions.Enable));

    /// <summary>Compiles <paramref name="trees"/> of <paramref name="dialect"/> into one assembly and loads it; fails on any error or warning.</summary>
    public static Assembly Compile(string name, RosDialect dialect, IEnumerable<SyntaxTree> trees)
    {
        CSharpCompilation compilation = Compilation(name, dialect, trees);
        using var image = new MemoryStream();
        Microsoft.CodeAnalysis.Emit.EmitResult result = compilation.Emit(image);
        Diagnostic[] problems = result.Diagnostics
            .Where(diagnostic => diagnostic.Severity >= DiagnosticSeverity.Warning && !Expected.Contains(diagnostic.Id))
            .ToArray();
        Assert.True(result.Success && problems.Length == 0, "The emitted code does not compile cleanly:\n" + string.Join("\n", problems.Select(problem => problem.ToString())));
        return Assembly.Load(image.ToArray());
    }
}

namespace RosSharp.MessageGeneration.Tool;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

/// <summary>
/// Parses and emits every definition in memory, collecting every problem rather than stopping at
/// the first, so that a run either has all its files or writes none.
/// </summary>
internal sealed class Generation
{
    private readonly RosDialect dialect;
    private readonly CSharpEmitterOptions options = CSharpEmitterOptions.Default;
    private readonly List<PlannedFile> files = new();
    private readonly Dictionary<string, string> classes = new(StringComparer.Ordinal);
    private readonly Dictionary<string, string> paths = new(StringComparer.OrdinalIgnoreCase);

    public Generation(RosDialect dialect)
    {
        this.dialect = dialect;
    }

    /// <summary>The files to write, in definition order.</summary>
    public IReadOnlyList<PlannedFile> Files => files;

    /// <summary>How many definitions were generated.</summary>
    public int Definitions { get; private set; }

    /// <summary>Definitions left out on purpose, as <c>pkg/Name</c>.</summary>
    public List<string> Skipped { get; } = new();

    /// <summary>Problems, each <c>file:line: problem</c> (or <c>file: problem</c> when it cannot be read).</summary>
    public List<string> Errors { get; } = new();

    /// <summary>Parses and emits <paramref name="source"/>, or records why it cannot be.</summary>
    public void Add(DefinitionSource source)
    {
        string name = Path.GetFileNameWithoutExtension(source.FullPath);
        // ROS 1's std_msgs/Time and Duration are the classes behind the time and duration primitives,
        // each one field of its own primitive; RosMsgGen leaves them out too.
        if (dialect == RosDialect.Ros1 && source.Package == "std_msgs" && name is "Time" or "Duration" && Path.GetExtension(source.FullPath) == ".msg")
        {
            Skipped.Add($"std_msgs/{name}");
            return;
        }

        string text;
        try
        {
            text = File.ReadAllText(source.FullPath);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            Errors.Add($"{source.DisplayPath}: cannot be read: {e.Message}");
            return;
        }

        IReadOnlyList<GeneratedFile> generated;
        InterfaceDefinition definition;
        try
        {
            definition = InterfaceParser.Parse(source.Package, source.DisplayPath, text, dialect);
            generated = CSharpEmitter.Emit(definition, options);
        }
        catch (MessageDefinitionException e)
        {
            Errors.Add(e.Message);
            return;
        }

        string folder = Path.Combine(NamespaceFolder(options.NamespaceOf(source.Package)), Path.GetExtension(source.FullPath).TrimStart('.'));
        foreach (GeneratedFile file in generated)
        {
            // Two definitions that make one class would not compile together, nor fit one file.
            string className = file.Namespace + "." + file.ClassName;
            string relative = Path.Combine(folder, file.FileName);
            if (classes.TryGetValue(className, out string? first) || paths.TryGetValue(relative, out first))
            {
                Errors.Add($"{source.DisplayPath}:1: makes the class {className}, which {first} makes too");
                return;
            }
        }

        foreach (GeneratedFile file in generated)
        {
            string relative = Path.Combine(folder, file.FileName);
            classes.Add(file.Namespace + "." + file.ClassName, source.DisplayPath);
            paths.Add(relative, source.DisplayPath);
            files.Add(new PlannedFile(relative, file.Text));
        }

        Definitions++;
    }

    /// <summary>The folder of a namespace: its part under the root namespace, one folder per dot (<c>Geometry</c>, <c>Nav2</c>; <c>My/Robot</c> for <c>…MessageTypes.My.Robot</c>).</summary>
    private string NamespaceFolder(string space)
    {
        string root = options.RootNamespace + ".";
        string part = space.StartsWith(root, StringComparison.Ordinal) ? space.Substring(root.Length) : space;
        return Path.Combine(part.Split('.'));
    }
}

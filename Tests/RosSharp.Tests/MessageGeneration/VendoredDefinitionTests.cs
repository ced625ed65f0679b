namespace RosSharp.Tests.MessageGeneration;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using RosSharp.MessageGeneration;
using RosSharp.Tests.Packaging;
using Xunit;

// The vendored standard definitions (MessageTypes/Definitions/) and the generator meet here: every
// file must parse in its dialect and emit, so the data and the parser cannot drift apart.
[TestKind(Kind.Unit)]
public class VendoredDefinitionTests
{
    /// <summary>
    /// ROS 1's std_msgs/Time and Duration are the classes behind the <c>time</c> and <c>duration</c>
    /// primitives (each is one field of its own primitive), written by hand as ROS# writes them.
    /// </summary>
    private static readonly HashSet<string> NotGenerated = new(StringComparer.Ordinal)
    {
        "ros1/std_msgs/msg/Time.msg",
        "ros1/std_msgs/msg/Duration.msg",
    };

    public static TheoryData<string> Dialects => new() { "ros1", "ros2" };

    [Theory]
    [MemberData(nameof(Dialects))]
    public void Every_vendored_definition_parses_emits_and_compiles_in_its_dialect(string dialect)
    {
        string root = SourceTree.PathOf("MessageTypes", "Definitions", dialect);
        string[] files = Directory.GetFiles(root, "*.*", SearchOption.AllDirectories)
            .Where(f => f.EndsWith(".msg", StringComparison.Ordinal) || f.EndsWith(".srv", StringComparison.Ordinal) || f.EndsWith(".action", StringComparison.Ordinal))
            .OrderBy(f => f, StringComparer.Ordinal)
            .ToArray();
        var failures = new List<string>();
        var definitions = new List<InterfaceDefinition>();

        foreach (string file in files)
        {
            string relative = Path.GetRelativePath(SourceTree.PathOf("MessageTypes", "Definitions"), file).Replace('\\', '/');
            if (NotGenerated.Contains(relative))
            {
                continue;
            }

            string package = Path.GetFileName(Path.GetDirectoryName(Path.GetDirectoryName(file))!);
            try
            {
                definitions.Add(InterfaceParser.Parse(package, Path.GetFileName(file), File.ReadAllText(file), dialect == "ros1" ? RosDialect.Ros1 : RosDialect.Ros2));
            }
            catch (MessageDefinitionException e)
            {
                failures.Add($"{relative}: {e.Message}");
            }
        }

        Assert.True(files.Length > 200, $"only {files.Length} definitions found under {root}");
        Assert.True(failures.Count == 0, $"{failures.Count} of {files.Length} definitions failed:\n" + string.Join("\n", failures.Take(40)));

        // All of a dialect in one compilation: every cross-package reference must resolve. ROS 1's
        // action wrappers derive from MessageTypes' hand-written actionlib bases, whose header is
        // the hand-written std_msgs/Header, so beside a generated std_msgs they cannot compile
        // until the standard packages are generated into MessageTypes itself; ROS 2's have no
        // such base and all compile. Their constructors take ROS#'s parameters, among them the
        // bases' std_msgs/Header and action_msgs/GoalInfo, so those two come from the referenced
        // MessageTypes (as when MessageTypes itself is built), not from a second copy generated here.
        InterfaceDefinition[] compiled = definitions
            .Where(d => dialect == "ros2" || d.Kind != InterfaceKind.Action)
            .Where(d => dialect != "ros2" || !((d.PackageName == "std_msgs" && d.Name == "Header") || (d.PackageName == "action_msgs" && d.Name == "GoalInfo")))
            .ToArray();
        Type[] types = GeneratedAssembly.Compile("Vendored" + dialect, compiled).GetExportedTypes();
        Assert.True(types.Length >= compiled.Length, $"{types.Length} classes from {compiled.Length} definitions");
    }
}

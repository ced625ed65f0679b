namespace RosSharp.Tests.MessageGeneration;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using RosSharp.MessageGeneration;
using RosSharp.Tests.Packaging;
using Xunit;

/// <summary>
/// The emitter's output, file by file, against the expected text in <c>MessageGeneration/Golden/&lt;case&gt;/</c>.
/// After an intended change to the output, rewrite them with <c>-e ROSSHARP_APPROVE_GOLDEN=1</c> and review the diff.
/// </summary>
[TestKind(Kind.Unit)]
public class CSharpEmitterGoldenTests
{
    private const string ApproveVariable = "ROSSHARP_APPROVE_GOLDEN";

    private static readonly Dictionary<string, Func<InterfaceDefinition>> Cases = new()
    {
        ["Ros2Tricky"] = () => Definitions.Parse("Tricky.msg", Definitions.Ros2Tricky, RosDialect.Ros2),
        ["Ros1Tricky"] = () => Definitions.Parse("Tricky.msg", Definitions.Ros1Tricky, RosDialect.Ros1),
        ["Ros1AddTwoInts"] = () => Definitions.Parse("AddTwoInts.srv", Definitions.Ros1AddTwoInts, RosDialect.Ros1),
        ["Ros2Trigger"] = () => Definitions.Parse("Trigger.srv", Definitions.Trigger, RosDialect.Ros2, "std_srvs"),
        ["Ros1Fibonacci"] = () => Definitions.Parse("Fibonacci.action", Definitions.Ros1Fibonacci, RosDialect.Ros1, "actionlib_tutorials"),
        ["Ros2Fibonacci"] = () => Definitions.Parse("Fibonacci.action", Definitions.Ros2Fibonacci, RosDialect.Ros2, "action_tutorials_interfaces"),
    };

    public static TheoryData<string> CaseNames() => new(Cases.Keys);

    [Theory]
    [MemberData(nameof(CaseNames))]
    public void The_emitted_files_are_the_expected_ones(string caseName)
    {
        IReadOnlyList<GeneratedFile> files = CSharpEmitter.Emit(Cases[caseName]());
        string folder = SourceTree.PathOf("Tests", "RosSharp.Tests", "MessageGeneration", "Golden", caseName);
        if (Environment.GetEnvironmentVariable(ApproveVariable) == "1")
        {
            if (Directory.Exists(folder))
            {
                Directory.Delete(folder, recursive: true);
            }

            Directory.CreateDirectory(folder);
            foreach (GeneratedFile file in files)
            {
                File.WriteAllText(Path.Combine(folder, file.FileName + ".txt"), file.Text);
            }

            return;
        }

        string[] expected = Directory.Exists(folder)
            ? Directory.GetFiles(folder, "*.cs.txt").Select(path => Path.GetFileName(path)[..^".txt".Length]).OrderBy(name => name, StringComparer.Ordinal).ToArray()
            : Array.Empty<string>();
        Assert.Equal(expected, files.Select(file => file.FileName).OrderBy(name => name, StringComparer.Ordinal).ToArray());
        foreach (GeneratedFile file in files)
        {
            string golden = File.ReadAllText(Path.Combine(folder, file.FileName + ".txt")).Replace("\r\n", "\n");
            Assert.True(golden == file.Text, $"{caseName}/{file.FileName} differs from its golden file. Emitted:\n{file.Text}");
        }
    }
}

namespace RosSharp.Tests.MessageGeneration;

using System;
using System.IO;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.MessageGeneration;
using RosSharp.Tests.Packaging;
using RosSharp.Tests.Programs;
using Xunit;

// rossharp-msggen as a user runs it: a separate process over folders on disk.
[TestKind(Kind.Programs)]
public class ToolTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(60);

    private const string Point = """
        # A point on a plane.
        int32 DIMENSIONS=2
        float64 x
        float64 y
        """;

    private const string AddTwo = """
        int64 a
        int64 b
        ---
        int64 sum
        """;

    private const string Count = """
        int32 target
        ---
        int32 reached
        ---
        int32 current
        """;

    [Fact]
    public async Task A_package_folder_becomes_one_file_per_class_with_what_the_library_emits()
    {
        using TemporaryFolder folder = TemporaryFolder.Create("msggen");
        string package = WritePackage(folder.PathOf("tool_test_msgs"), ("msg/Point2.msg", Point), ("srv/AddTwo.srv", AddTwo), ("action/Count.action", Count));
        string output = folder.PathOf("out");

        await using ProgramProcess tool = ProgramProcess.Start(Project, Program, "--ros", "2", "--output", output, package);

        Assert.True(await tool.ExitCodeAsync(Limit) == 0, tool.AllText);
        // A message, a service's two (four: ROS 2 names them <Name>_Request and _Response too), an action's three and its four wrappers.
        Assert.Contains($"Wrote 12 files from 3 definitions in 1 package to {output}.", tool.Output);
        string[] expected =
        {
            "ToolTest/action/CountAction.cs", "ToolTest/action/CountActionFeedback.cs", "ToolTest/action/CountActionGoal.cs",
            "ToolTest/action/CountActionResult.cs", "ToolTest/action/CountFeedback.cs", "ToolTest/action/CountGoal.cs",
            "ToolTest/action/CountResult.cs", "ToolTest/msg/Point2.cs", "ToolTest/srv/AddTwoRequest.cs", "ToolTest/srv/AddTwoResponse.cs",
            "ToolTest/srv/AddTwo_Request.cs", "ToolTest/srv/AddTwo_Response.cs",
        };
        // Exactly these: no temporary file is left beside them.
        Assert.Equal(expected, FilesUnder(output));

        // What the library emits for the same definitions, so the tool adds and loses nothing.
        foreach ((string file, string text) in new[] { ("Point2.msg", Point), ("AddTwo.srv", AddTwo), ("Count.action", Count) })
        {
            InterfaceDefinition definition = InterfaceParser.Parse("tool_test_msgs", file, text, RosDialect.Ros2);
            foreach (GeneratedFile generated in CSharpEmitter.Emit(definition))
            {
                Assert.Equal(generated.Text, File.ReadAllText(Path.Combine(output, "ToolTest", Path.GetExtension(file).TrimStart('.'), generated.FileName)));
            }
        }

        string point = File.ReadAllText(Path.Combine(output, "ToolTest", "msg", "Point2.cs"));
        Assert.Contains("namespace RosSharp.RosBridgeClient.MessageTypes.ToolTest;", point, StringComparison.Ordinal);
        Assert.Contains("public class Point2 : Message", point, StringComparison.Ordinal);
        Assert.Contains("public const string RosMessageName = \"tool_test_msgs/msg/Point2\";", point, StringComparison.Ordinal);
        Assert.Contains("public const string RosMessageName = \"tool_test_msgs/srv/AddTwo\";", File.ReadAllText(Path.Combine(output, "ToolTest", "srv", "AddTwoRequest.cs")), StringComparison.Ordinal);
    }

    [Fact]
    public async Task A_folder_of_packages_is_searched_at_any_depth_and_package_xml_names_a_package()
    {
        using TemporaryFolder folder = TemporaryFolder.Create("msggen");
        // The folder is not the package's name: package.xml's <name> is, as catkin and colcon read it.
        string first = WritePackage(folder.PathOf("src", "first"), ("msg/Pose1.msg", "float64 x\n"));
        File.WriteAllText(Path.Combine(first, "package.xml"), "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name>alpha_msgs</name>\n</package>\n");
        WritePackage(folder.PathOf("src", "deeper", "beta_msgs"), ("msg/Uses.msg", "alpha_msgs/Pose1 pose\nHeader header\n"));
        string output = folder.PathOf("out");

        await using ProgramProcess tool = ProgramProcess.Start(Project, Program, "--ros", "1", "-o", output, folder.PathOf("src"));

        Assert.True(await tool.ExitCodeAsync(Limit) == 0, tool.AllText);
        Assert.Contains($"Wrote 2 files from 2 definitions in 2 packages to {output}.", tool.Output);
        Assert.Equal(new[] { "Alpha/msg/Pose1.cs", "Beta/msg/Uses.cs" }, FilesUnder(output));
        string uses = File.ReadAllText(Path.Combine(output, "Beta", "msg", "Uses.cs"));
        Assert.Contains("public const string RosMessageName = \"beta_msgs/Uses\";", uses, StringComparison.Ordinal);
        Assert.Contains("MessageTypes.Alpha.Pose1 pose", uses, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public async Task A_bad_definition_is_named_with_its_line_and_nothing_is_written(bool outputExists)
    {
        using TemporaryFolder folder = TemporaryFolder.Create("msggen");
        string package = WritePackage(
            folder.PathOf("tool_test_msgs"),
            ("msg/Good.msg", "int32 x\n"),
            ("msg/Twice.msg", "int32 a\nfloat64 b\nint32 a\n"),
            // Valid ROS, but not a C# member: the emitter's refusal is reported the same way.
            ("msg/Named.msg", "int32 ok\nstring RosMessageName\n"),
            ("action/Count.action", Count));
        string output = folder.PathOf("out");
        if (outputExists)
        {
            Directory.CreateDirectory(output);
            File.WriteAllText(Path.Combine(output, "keep.txt"), "mine");
        }

        await using ProgramProcess tool = ProgramProcess.Start(Project, Program, "--ros", "2", "--output", output, package);

        Assert.Equal(1, await tool.ExitCodeAsync(Limit));
        // Every problem, not only the first, each as file:line: problem.
        Assert.Contains(tool.Errors, line => line.StartsWith(Path.Combine(package, "msg", "Twice.msg") + ":3: ", StringComparison.Ordinal) && line.Contains("defined twice", StringComparison.Ordinal));
        Assert.Contains(tool.Errors, line => line.StartsWith(Path.Combine(package, "msg", "Named.msg") + ":2: ", StringComparison.Ordinal));
        Assert.Contains("rossharp-msggen: 2 problems; nothing written.", tool.Errors);
        Assert.DoesNotContain(tool.Output, line => line.StartsWith("Wrote", StringComparison.Ordinal));
        if (outputExists)
        {
            Assert.Equal(new[] { "keep.txt" }, FilesUnder(output));
            Assert.Equal("mine", File.ReadAllText(Path.Combine(output, "keep.txt")));
            Assert.Empty(Directory.GetDirectories(output));
        }
        else
        {
            Assert.False(Directory.Exists(output), "the output folder was made");
        }
    }

    [Theory]
    [InlineData(null, "Alpha", "alpha_msgs/Pose1")]
    [InlineData("gamma_msgs", "Gamma", "gamma_msgs/Pose1")]
    public async Task A_single_file_belongs_to_the_package_above_its_msg_folder_unless_package_name_says_otherwise(string? packageName, string folderName, string rosName)
    {
        using TemporaryFolder folder = TemporaryFolder.Create("msggen");
        string package = WritePackage(folder.PathOf("alpha_msgs"), ("msg/Pose1.msg", "float64 x\n"), ("msg/Other.msg", "float64 y\n"));
        string output = folder.PathOf("out");
        string[] options = packageName is null ? Array.Empty<string>() : new[] { "--package-name", packageName };

        await using ProgramProcess tool = ProgramProcess.Start(Project, Program, new[] { "--ros", "1", "--output", output, Path.Combine(package, "msg", "Pose1.msg") }.Concat(options).ToArray());

        Assert.True(await tool.ExitCodeAsync(Limit) == 0, tool.AllText);
        Assert.Equal(new[] { $"{folderName}/msg/Pose1.cs" }, FilesUnder(output));
        Assert.Contains($"public const string RosMessageName = \"{rosName}\";", File.ReadAllText(Path.Combine(output, folderName, "msg", "Pose1.cs")), StringComparison.Ordinal);
    }

    [Fact]
    public async Task Two_definitions_that_make_one_class_are_a_problem_and_nothing_is_written()
    {
        using TemporaryFolder folder = TemporaryFolder.Create("msggen");
        // The action's goal is CountGoal too.
        string package = WritePackage(folder.PathOf("tool_test_msgs"), ("action/Count.action", Count), ("msg/CountGoal.msg", "int32 x\n"));
        string output = folder.PathOf("out");

        await using ProgramProcess tool = ProgramProcess.Start(Project, Program, "--ros", "2", "--output", output, package);

        Assert.Equal(1, await tool.ExitCodeAsync(Limit));
        // msg/ is read before action/, so the action is the second to claim the class.
        Assert.Contains(tool.Errors, line => line.StartsWith(Path.Combine(package, "action", "Count.action") + ":1: ", StringComparison.Ordinal)
            && line.Contains("RosSharp.RosBridgeClient.MessageTypes.ToolTest.CountGoal", StringComparison.Ordinal)
            && line.Contains(Path.Combine(package, "msg", "CountGoal.msg"), StringComparison.Ordinal));
        Assert.False(Directory.Exists(output), "the output folder was made");
    }

    [Fact]
    public async Task A_file_that_cannot_be_written_undoes_the_files_and_folders_already_written()
    {
        using TemporaryFolder folder = TemporaryFolder.Create("msggen");
        WritePackage(folder.PathOf("src", "alpha_msgs"), ("msg/First.msg", "int32 x\n"));
        WritePackage(folder.PathOf("src", "beta_msgs"), ("msg/Second.msg", "int32 y\n"));
        string output = folder.PathOf("out");
        // A file where beta_msgs' folder must go: Alpha/msg/First.cs is staged before Beta fails.
        Directory.CreateDirectory(output);
        File.WriteAllText(Path.Combine(output, "Beta"), "in the way");

        await using ProgramProcess tool = ProgramProcess.Start(Project, Program, "--ros", "2", "--output", output, folder.PathOf("src"));

        Assert.Equal(1, await tool.ExitCodeAsync(Limit));
        Assert.Contains(tool.Errors, line => line.StartsWith(output + ": cannot write: ", StringComparison.Ordinal));
        Assert.Equal(new[] { "Beta" }, FilesUnder(output));
        Assert.Empty(Directory.GetDirectories(output));
    }

    [Fact]
    public async Task Help_exits_zero_and_names_the_flags_and_the_layout()
    {
        await using ProgramProcess tool = ProgramProcess.Start(Project, Program, "--help");

        Assert.Equal(0, await tool.ExitCodeAsync(Limit));
        string help = string.Join('\n', tool.Output);
        foreach (string flag in new[] { "--ros <1|2>", "--output <DIR>", "--package-name <NAME>", "<PATH>...", "DIR/<Package>/<msg|srv|action>/<Class>.cs" })
        {
            Assert.Contains(flag, help, StringComparison.Ordinal);
        }
    }

    [Theory]
    [InlineData("PATH")]
    [InlineData("--ros 3 PATH")]
    [InlineData("--ros 2")]
    [InlineData("--ros 2 --no-such-flag PATH")]
    public async Task Bad_usage_exits_two_and_writes_nothing(string args)
    {
        using TemporaryFolder folder = TemporaryFolder.Create("msggen");
        string package = WritePackage(folder.PathOf("tool_test_msgs"), ("msg/Good.msg", "int32 x\n"));
        string output = folder.PathOf("out");

        await using ProgramProcess tool = ProgramProcess.Start(Project, Program, args.Split(' ').Select(arg => arg == "PATH" ? package : arg).Concat(new[] { "--output", output }).ToArray());

        Assert.Equal(2, await tool.ExitCodeAsync(Limit));
        Assert.Contains(tool.Errors, line => line.StartsWith("error: ", StringComparison.Ordinal));
        Assert.Contains("Try 'rossharp-msggen --help'.", tool.Errors);
        Assert.False(Directory.Exists(output), "the output folder was made");
    }

    [Theory]
    [InlineData("2", "ros2", "std_msgs/msg/Header")]
    [InlineData("1", "ros1", "std_msgs/Header")]
    public async Task The_vendored_std_msgs_package_generates_one_file_per_message(string ros, string dialect, string header)
    {
        string package = SourceTree.PathOf("MessageTypes", "Definitions", dialect, "std_msgs");
        // ROS 1's Time and Duration are MessageTypes' hand-written classes behind the time and duration primitives.
        string[] messages = Directory.GetFiles(Path.Combine(package, "msg"), "*.msg")
            .Select(Path.GetFileNameWithoutExtension)
            .Where(name => ros == "2" || name is not ("Time" or "Duration"))
            .Select(name => $"Std/msg/{name}.cs")
            .Order(StringComparer.Ordinal)
            .ToArray();
        using TemporaryFolder folder = TemporaryFolder.Create("msggen");
        string output = folder.PathOf("out");

        await using ProgramProcess tool = ProgramProcess.Start(Project, Program, "--ros", ros, "--output", output, package);

        Assert.True(await tool.ExitCodeAsync(Limit) == 0, tool.AllText);
        Assert.True(messages.Length >= 29, $"only {messages.Length} messages in {package}");
        Assert.Contains($"Wrote {messages.Length} files from {messages.Length} definitions in 1 package to {output}.", tool.Output);
        Assert.Equal(ros == "1", tool.Output.Contains("Left out std_msgs/Duration, std_msgs/Time: RosSharp.MessageTypes.Ros1 has them by hand."));
        Assert.Equal(messages, FilesUnder(output));
        Assert.Contains($"public const string RosMessageName = \"{header}\";", File.ReadAllText(Path.Combine(output, "Std", "msg", "Header.cs")), StringComparison.Ordinal);
    }

    private const string Project = "MessageGeneration/Tool";

    private const string Program = "rossharp-msggen";

    /// <summary>Writes a package folder's definitions, each at its path under <paramref name="folder"/>; returns the folder.</summary>
    private static string WritePackage(string folder, params (string Path, string Text)[] files)
    {
        foreach ((string path, string text) in files)
        {
            string file = Path.Combine(folder, path);
            Directory.CreateDirectory(Path.GetDirectoryName(file)!);
            File.WriteAllText(file, text);
        }

        return folder;
    }

    /// <summary>Every file under <paramref name="folder"/>, relative with '/', in ordinal order.</summary>
    private static string[] FilesUnder(string folder) =>
        Directory.GetFiles(folder, "*", SearchOption.AllDirectories)
            .Select(file => Path.GetRelativePath(folder, file).Replace('\\', '/'))
            .Order(StringComparer.Ordinal)
            .ToArray();
}

namespace RosSharp.Tests.Packaging;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Linq;
using System.Text.RegularExpressions;
using System.Threading.Tasks;
using System.Xml.Linq;
using RosSharp.Samples.Fibonacci;
using RosSharp.Samples.Fibonacci.Ros2;
using RosSharp.Tests.EndToEnd;
using Xunit;
using Xunit.Abstractions;
using Ros1Sample = RosSharp.Samples.Fibonacci.Ros1;
using Ros2 = ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using Ros2Fib = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

/// <summary>
/// The packages as a user gets them: packed from this tree into a folder, referenced by version
/// from console projects outside the repository (one per dialect, each with one package reference
/// and ROS#'s own Fibonacci files unmodified), built and run against the embedded bridge.
/// Slow (pack, restore and three builds: a minute or two), so it is one test.
/// </summary>
[TestKind(Kind.Packaging)]
public class ConsumerPackageTests
{
    /// <summary>Each package and the RosSharp packages it depends on.</summary>
    private static readonly Dictionary<string, string[]> Packages = new()
    {
        ["RosSharp.Messages"] = Array.Empty<string>(),
        ["RosSharp.RosBridgeProtocol"] = new[] { "RosSharp.Messages" },
        ["RosSharp.RosBridgeClient"] = new[] { "RosSharp.Messages", "RosSharp.RosBridgeProtocol" },
        ["RosSharp.MessageTypes.Ros1"] = new[] { "RosSharp.Messages" },
        ["RosSharp.MessageTypes.Ros2"] = new[] { "RosSharp.Messages" },
        ["RosSharp.Actions"] = new[] { "RosSharp.RosBridgeClient" },
        ["RosSharp.Actions.Ros1"] = new[] { "RosSharp.Actions", "RosSharp.MessageTypes.Ros1" },
        ["RosSharp.Actions.Ros2"] = new[] { "RosSharp.Actions", "RosSharp.MessageTypes.Ros2" },
        ["RosSharp.MessageGeneration.SourceGenerator"] = Array.Empty<string>(),
    };

    /// <summary>The folder of each package's project, which is named after the package.</summary>
    private static readonly Dictionary<string, string> Folders = new()
    {
        ["RosSharp.Messages"] = "MessageTypes/Base",
        ["RosSharp.RosBridgeProtocol"] = "RosBridgeProtocol",
        ["RosSharp.RosBridgeClient"] = "RosBridgeClient",
        ["RosSharp.MessageTypes.Ros1"] = "MessageTypes/Ros1",
        ["RosSharp.MessageTypes.Ros2"] = "MessageTypes/Ros2",
        ["RosSharp.Actions"] = "Actions/Core",
        ["RosSharp.Actions.Ros1"] = "Actions/Ros1",
        ["RosSharp.Actions.Ros2"] = "Actions/Ros2",
        ["RosSharp.MessageGeneration.SourceGenerator"] = "MessageGeneration/SourceGenerator",
    };

    private static readonly TimeSpan BuildLimit = TimeSpan.FromMinutes(5);
    private static readonly TimeSpan QuickLimit = TimeSpan.FromMinutes(1);

    private readonly ITestOutputHelper output;

    public ConsumerPackageTests(ITestOutputHelper output)
    {
        this.output = output;
    }

    [Fact]
    public async Task Console_projects_referencing_one_dialect_package_by_version_compile_ROS_sharp_code_unmodified_and_get_Fibonacci_results_through_the_bridge()
    {
        using TemporaryFolder work = TemporaryFolder.Create("rossharp-consumer");
        string feed = work.PathOf("feed");

        // Pack: the libraries only, built in the work folder (ArtifactsPath) so the repository's
        // bin/ and obj/ are neither used nor touched; a unique version so that no package cached
        // by an earlier run can stand in for this one.
        string suffix = "consumer-" + Guid.NewGuid().ToString("N")[..12];
        File.WriteAllText(work.PathOf("packages.slnx"), new XElement("Solution",
            Packages.Keys.Select(name => new XElement("Project", new XAttribute("Path", SourceTree.PathOf(Folders[name], name + ".csproj"))))).ToString());
        await DotnetAsync(work.Path, BuildLimit, null, "pack", "packages.slnx", "-c", "Release", "-o", feed, "--version-suffix", suffix, "-p:ArtifactsPath=" + work.PathOf("artifacts"), "-nodeReuse:false");

        string version = Regex.Match(Path.GetFileName(Directory.GetFiles(feed, "RosSharp.Messages.*.nupkg").Single()), @"^RosSharp\.Messages\.(.+)\.nupkg$").Groups[1].Value;
        Assert.EndsWith("-" + suffix, version);
        foreach ((string package, string[] dependencies) in Packages)
        {
            AssertPackageContents(Path.Combine(feed, $"{package}.{version}.nupkg"), package, version, dependencies);
            // The generator is no library a program links to, so it has no symbols to debug into.
            Assert.True(package == "RosSharp.MessageGeneration.SourceGenerator" || File.Exists(Path.Combine(feed, $"{package}.{version}.snupkg")), $"{package} has no symbol package.");
        }

        // Consume: the machine's sources for everything but RosSharp.*, which only the feed may serve.
        ChildProcessResult sources = await DotnetAsync(work.Path, QuickLimit, null, "nuget", "list", "source", "--format", "detailed");
        string[] machineSources = Regex.Matches(sources.Output, @"^\s*\d+\.\s+(?<name>.+?)\s+\[Enabled\]\s*$", RegexOptions.Multiline).Select(match => match.Groups["name"].Value).ToArray();
        string machinePackages = Regex.Match((await DotnetAsync(work.Path, QuickLimit, null, "nuget", "locals", "global-packages", "--list")).Output, @"global-packages:\s*(?<path>.+?)\s*$", RegexOptions.Multiline).Groups["path"].Value;

        // NUGET_PACKAGES would override the consumers' own packages folder.
        var isolated = new Dictionary<string, string?> { ["NUGET_PACKAGES"] = null };
        var consumers = new Dictionary<int, string>();
        foreach (int dialect in new[] { 1, 2 })
        {
            string consumer = work.PathOf("consumer-ros" + dialect);
            Directory.CreateDirectory(consumer);
            ConsumerProject.Write(consumer, "RosSharp.Actions.Ros" + dialect, version, feed, work.PathOf("packages"), machinePackages, machineSources);
            await DotnetAsync(consumer, BuildLimit, isolated, "build", "-c", "Release", "-nodeReuse:false");
            Assert.True(Directory.Exists(work.PathOf("packages", "rossharp.actions.ros" + dialect, version.ToLowerInvariant())), $"RosSharp.Actions.Ros{dialect} was not restored from the packed folder.");
            consumers[dialect] = Path.Combine(consumer, "bin", "Release", "net10.0", "Consumer.dll");
        }

        // One package per dialect: the ROS 1 program has none of ROS 2's assemblies, and the other way round.
        Assert.False(File.Exists(work.PathOf("consumer-ros1", "bin", "Release", "net10.0", "RosSharp.MessageTypes.Ros2.dll")));
        Assert.False(File.Exists(work.PathOf("consumer-ros2", "bin", "Release", "net10.0", "RosSharp.MessageTypes.Ros1.dll")));

        // Run: against the embedded bridge, with the repository's Fibonacci servers.
        const int Order = 10;
        await using BridgeSession session = await BridgeSession.StartAsync();
        string ros2Action = BridgeSession.UniqueName("fibonacci");
        await using var ros2Server = new Ros2.ActionServer<Ros2Fib.FibonacciGoal, Ros2Fib.FibonacciFeedback, Ros2Fib.FibonacciResult>(
            await session.ConnectAsync(), ros2Action, new FibonacciExecutor(TimeSpan.Zero).ExecuteAsync, validate: FibonacciExecutor.Validate);
        await ros2Server.StartAsync();
        string[] ros2 = await RunAsync(consumers[2], session, ros2Action, Order);
        string expected = string.Join(", ", FibonacciSequence.Of(Order));
        Assert.Contains("Generated: consumer_msgs/msg/Ping frame map", ros2);
        Assert.Contains("ROS# status: STATUS_SUCCEEDED", ros2);
        Assert.Contains("ROS# result: " + expected, ros2);
        Assert.Contains("Status: STATUS_SUCCEEDED", ros2);
        Assert.Contains("Result: " + expected, ros2);
        Assert.Equal("Feedback: " + expected, ros2.Last(line => line.StartsWith("Feedback: ", StringComparison.Ordinal)));

        string ros1Action = BridgeSession.UniqueName("fibonacci");
        var ros1Server = new Ros1Sample.FibonacciActionServer(ros1Action, await session.ConnectAsync(), _ => { }) { StepDelay = TimeSpan.Zero };
        ros1Server.Initialize();
        try
        {
            string[] ros1 = await RunAsync(consumers[1], session, ros1Action, Order);
            Assert.Contains("ROS# status: SUCCEEDED", ros1);
            Assert.Contains("ROS# result: " + string.Join(",", FibonacciSequence.Of(Order)), ros1);
        }
        finally
        {
            ros1Server.Terminate();
        }
    }

    private async Task<string[]> RunAsync(string program, BridgeSession session, string actionName, int order)
    {
        var isolated = new Dictionary<string, string?> { ["NUGET_PACKAGES"] = null };
        ChildProcessResult run = await DotnetAsync(Path.GetDirectoryName(program)!, QuickLimit, isolated, program, session.Bridge.Uri.ToString(), actionName, order.ToString(System.Globalization.CultureInfo.InvariantCulture));
        return run.Output.Split('\n', StringSplitOptions.RemoveEmptyEntries).Select(line => line.TrimEnd('\r')).ToArray();
    }

    /// <summary>What the issue asks of each package: the readme, the license, XML docs next to each assembly, and its dependencies.</summary>
    private static void AssertPackageContents(string nupkg, string package, string version, string[] dependsOn)
    {
        using ZipArchive archive = ZipFile.OpenRead(nupkg);
        string[] entries = archive.Entries.Select(entry => entry.FullName).ToArray();
        Assert.Contains("README.md", entries);
        if (package == "RosSharp.MessageGeneration.SourceGenerator")
        {
            // Runs in the compiler only: the dll where analyzers go and the props that show it the metadata, no lib/.
            Assert.Contains($"analyzers/dotnet/cs/{package}.dll", entries);
            Assert.Contains($"build/{package}.props", entries);
            Assert.DoesNotContain(entries, entry => entry.StartsWith("lib/", StringComparison.Ordinal));
        }
        else
        {
            foreach (string framework in new[] { "netstandard2.1", "net10.0" })
            {
                Assert.Contains($"lib/{framework}/{package}.dll", entries);
                Assert.Contains($"lib/{framework}/{package}.xml", entries);
            }
        }

        using Stream nuspecStream = archive.GetEntry(package + ".nuspec")!.Open();
        XElement metadata = XDocument.Load(nuspecStream).Root!.Elements().Single(element => element.Name.LocalName == "metadata");
        XElement Field(string name) => metadata.Elements().Single(element => element.Name.LocalName == name);
        Assert.Equal("README.md", Field("readme").Value);
        Assert.Equal("Apache-2.0", Field("license").Value);
        string[] dependencies = metadata.Descendants().Where(element => element.Name.LocalName == "dependency" && element.Attribute("id")!.Value.StartsWith("RosSharp.", StringComparison.Ordinal))
            .Select(element => $"{element.Attribute("id")!.Value} {element.Attribute("version")!.Value}")
            .Distinct()
            .OrderBy(text => text, StringComparer.Ordinal)
            .ToArray();
        string[] expected = dependsOn.Select(dependency => $"{dependency} {version}").OrderBy(text => text, StringComparer.Ordinal).ToArray();
        if (package == "RosSharp.Actions.Ros2")
        {
            // The targets that define ROS2 in a ROS 2 program, as ROS#'s ROS 2 package does.
            Assert.Contains("build/RosSharp.Actions.Ros2.targets", entries);
        }

        Assert.Equal(expected, dependencies);
    }

    private async Task<ChildProcessResult> DotnetAsync(string folder, TimeSpan limit, IReadOnlyDictionary<string, string?>? environment, params string[] arguments)
    {
        ChildProcessResult result = await ChildProcess.RunDotnetAsync(folder, limit, environment, arguments);
        output.WriteLine($"dotnet {string.Join(" ", arguments.Take(2))}: exit {result.ExitCode} in {result.Duration.TotalSeconds:0.0} s");
        Assert.True(result.ExitCode == 0, $"dotnet {string.Join(" ", arguments)} (in {folder}) exited {result.ExitCode}.\n{result.Tail()}");
        return result;
    }
}

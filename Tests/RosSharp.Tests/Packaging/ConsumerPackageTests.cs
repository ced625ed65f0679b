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
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.Samples.Fibonacci;
using RosSharp.Samples.Fibonacci.Ros2;
using RosSharp.Tests.EndToEnd;
using Xunit;
using Xunit.Abstractions;

/// <summary>
/// The packages as a user gets them: packed from this tree into a folder, referenced by version
/// from a console project outside the repository, built and run against the embedded bridge.
/// Slow (pack, restore and two builds: about a minute), so it is one test.
/// </summary>
public class ConsumerPackageTests
{
    private static readonly string[] Packages = { "RosSharp.RosBridgeClient", "RosSharp.MessageTypes", "RosSharp.Actions" };
    private static readonly TimeSpan BuildLimit = TimeSpan.FromMinutes(5);
    private static readonly TimeSpan QuickLimit = TimeSpan.FromMinutes(1);

    private readonly ITestOutputHelper output;

    public ConsumerPackageTests(ITestOutputHelper output)
    {
        this.output = output;
    }

    [Fact]
    public async Task A_console_project_referencing_RosSharp_Actions_by_version_from_the_packed_folder_gets_a_Fibonacci_result_through_the_bridge()
    {
        using TemporaryFolder work = TemporaryFolder.Create("rossharp-consumer");
        string feed = work.PathOf("feed");
        string consumer = work.PathOf("consumer");
        Directory.CreateDirectory(consumer);

        // Pack: the three libraries only, built in the work folder (ArtifactsPath) so the
        // repository's bin/ and obj/ are neither used nor touched; a unique version so that no
        // package cached by an earlier run can stand in for this one.
        string suffix = "consumer-" + Guid.NewGuid().ToString("N")[..12];
        File.WriteAllText(work.PathOf("packages.slnx"), new XElement("Solution",
            Packages.Select(name => new XElement("Project", new XAttribute("Path", SourceTree.PathOf(name["RosSharp.".Length..], name["RosSharp.".Length..] + ".csproj"))))).ToString());
        await DotnetAsync(work.Path, BuildLimit, null, "pack", "packages.slnx", "-c", "Release", "-o", feed, "--version-suffix", suffix, "-p:ArtifactsPath=" + work.PathOf("artifacts"), "-nodeReuse:false");

        string version = Regex.Match(Path.GetFileName(Directory.GetFiles(feed, "RosSharp.Actions.*.nupkg").Single()), @"^RosSharp\.Actions\.(.+)\.nupkg$").Groups[1].Value;
        Assert.EndsWith("-" + suffix, version);
        foreach (string package in Packages)
        {
            AssertPackageContents(Path.Combine(feed, $"{package}.{version}.nupkg"), package, version);
            Assert.True(File.Exists(Path.Combine(feed, $"{package}.{version}.snupkg")), $"{package} has no symbol package.");
        }

        // Consume: the machine's sources for everything but RosSharp.*, which only the feed may serve.
        ChildProcessResult sources = await DotnetAsync(consumer, QuickLimit, null, "nuget", "list", "source", "--format", "detailed");
        string[] machineSources = Regex.Matches(sources.Output, @"^\s*\d+\.\s+(?<name>.+?)\s+\[Enabled\]\s*$", RegexOptions.Multiline).Select(match => match.Groups["name"].Value).ToArray();
        string machinePackages = Regex.Match((await DotnetAsync(consumer, QuickLimit, null, "nuget", "locals", "global-packages", "--list")).Output, @"global-packages:\s*(?<path>.+?)\s*$", RegexOptions.Multiline).Groups["path"].Value;
        ConsumerProject.Write(consumer, version, feed, work.PathOf("packages"), machinePackages, machineSources);

        // NUGET_PACKAGES would override the consumer's own packages folder.
        var isolated = new Dictionary<string, string?> { ["NUGET_PACKAGES"] = null };
        await DotnetAsync(consumer, BuildLimit, isolated, "build", "-c", "Release", "-nodeReuse:false");
        Assert.True(Directory.Exists(work.PathOf("packages", "rossharp.actions", version.ToLowerInvariant())), "RosSharp.Actions was not restored from the packed folder.");

        // Run: against the embedded bridge, with the repository's ROS 2 Fibonacci server on the async face.
        await using BridgeSession session = await BridgeSession.StartAsync();
        string actionName = BridgeSession.UniqueName("fibonacci");
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            await session.ConnectAsync(), actionName, new FibonacciExecutor(TimeSpan.Zero).ExecuteAsync, validate: FibonacciExecutor.Validate);
        await server.StartAsync();

        const int Order = 10;
        ChildProcessResult run = await DotnetAsync(consumer, QuickLimit, isolated, Path.Combine(consumer, "bin", "Release", "net10.0", "Consumer.dll"), session.Bridge.Uri.ToString(), actionName, Order.ToString(System.Globalization.CultureInfo.InvariantCulture));
        string[] lines = run.Output.Split('\n', StringSplitOptions.RemoveEmptyEntries);
        string expected = string.Join(", ", FibonacciSequence.Of(Order));
        Assert.Contains("Status: STATUS_SUCCEEDED", lines);
        Assert.Contains("Result: " + expected, lines);
        Assert.Equal("Feedback: " + expected, lines.Last(line => line.StartsWith("Feedback: ", StringComparison.Ordinal)));
    }

    /// <summary>What the issue asks of each package: the readme, the license, XML docs next to each assembly, and Actions' dependencies.</summary>
    private static void AssertPackageContents(string nupkg, string package, string version)
    {
        using ZipArchive archive = ZipFile.OpenRead(nupkg);
        string[] entries = archive.Entries.Select(entry => entry.FullName).ToArray();
        Assert.Contains("README.md", entries);
        foreach (string framework in new[] { "netstandard2.1", "net10.0" })
        {
            Assert.Contains($"lib/{framework}/{package}.dll", entries);
            Assert.Contains($"lib/{framework}/{package}.xml", entries);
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
        string[] expected = package switch
        {
            "RosSharp.Actions" => new[] { $"RosSharp.MessageTypes {version}", $"RosSharp.RosBridgeClient {version}" },
            "RosSharp.MessageTypes" => new[] { $"RosSharp.RosBridgeClient {version}" },
            _ => Array.Empty<string>(),
        };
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

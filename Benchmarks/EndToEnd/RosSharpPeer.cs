namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Formats.Tar;
using System.IO;
using System.Linq;
using System.Security.Cryptography;
using System.Text;
using System.Text.Json;
using System.Text.RegularExpressions;
using System.Threading.Tasks;

/// <summary>
/// ROS# (siemens/ros-sharp) as a peer: its <c>Libraries/RosBridgeClient</c>, taken from a source the
/// user names and built at benchmark time in a temporary directory outside the repository into the
/// publisher program of <c>Benchmarks/rossharp-peer</c>, a plain <c>Publish</c> loop on ROS#'s
/// <c>WebSocketNetProtocol</c> and default serializer. Nothing of ROS# is kept in this repository.
/// </summary>
public sealed class RosSharpPeer
{
    /// <summary>The environment variable naming the ROS# source when <c>--rossharp-source</c> is not given.</summary>
    public const string SourceVariable = "ROSSHARP_UPSTREAM_SOURCE";

    private const string Library = "Libraries/RosBridgeClient";
    private static readonly string Template = Path.Combine(RepositoryPaths.Benchmarks, "rossharp-peer");
    private static readonly string Dotnet = Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet";
    private readonly string program;
    private readonly ConcurrentDictionary<string, ConcurrentBag<(double LoopMilliseconds, long PeakWorkingSet)>> said = new();

    private RosSharpPeer(string program, string label)
    {
        this.program = program;
        Label = label;
    }

    /// <summary>What the rows call it: ROS#'s version (its csproj's) and where it came from (a commit, or a folder).</summary>
    public string Label { get; }

    /// <summary>
    /// The peer built from <paramref name="source"/> (a ros-sharp git directory, bare or not, at its
    /// HEAD; or a folder holding <c>Libraries/RosBridgeClient</c>, or that folder itself), or why not.
    /// </summary>
    public static async Task<(RosSharpPeer? Peer, string? WhyNot)> PrepareAsync(string? source)
    {
        if (string.IsNullOrWhiteSpace(source))
        {
            return (null, $"not measured: no ROS# source given (--rossharp-source <ros-sharp git directory or folder>, or {SourceVariable})");
        }

        string root = Path.GetFullPath(source);
        string work = Path.Combine(Path.GetTempPath(), "rossharp-peer", Hash(root));
        string? library = FolderLibrary(root);
        string origin;
        if (library is not null)
        {
            origin = "folder " + root;
        }
        else if (await GitAsync(root, "rev-parse", "--verify", "HEAD^{commit}") is { ExitCode: 0 } head)
        {
            string commit = head.Output.Trim();
            origin = commit[..7];
            library = Path.Combine(work, "src-" + commit, Library);
            if (!File.Exists(Path.Combine(library, "RosSocket.cs")) && await ExportAsync(root, commit, Path.Combine(work, "src-" + commit)) is string failed)
            {
                return (null, "not measured: " + failed);
            }
        }
        else
        {
            return (null, $"not measured: {root} is neither a ros-sharp git directory nor a folder holding {Library}");
        }

        Progress($"ROS#: building {Library} of {origin} in {work}");
        if (await BuildAsync(library, Path.Combine(work, "build")) is string error)
        {
            return (null, "not measured: the ROS# peer did not build: " + error);
        }

        string label = $"ROS# {Version(library)} ({origin})";
        return (new RosSharpPeer(Path.Combine(work, "build", "out", "RosSharpPeer.dll"), label), null);
    }

    /// <summary>One run of <paramref name="topic"/>'s messages of <paramref name="bytes"/>, as roslibjs's.</summary>
    public Task<LoopResult> RunAsync(BenchTopic topic, int bytes, int warmup, int count) =>
        PeerProcess.ThroughputAsync(
            "ROS#",
            topic,
            bytes,
            warmup,
            count,
            args => PeerProcess.Start(Dotnet, Path.GetDirectoryName(program)!, new[] { program }.Concat(args)),
            line => said.GetOrAdd(topic.Name, _ => new()).Add((line.GetProperty("loop_ms").GetDouble(), line.GetProperty("peak_working_set").GetInt64())));

    /// <summary>
    /// What its runs of <paramref name="topic"/> said of themselves: the median time its loop of
    /// <c>Publish</c> calls took to return, and its largest peak working set then.
    /// </summary>
    public (double LoopMilliseconds, long PeakWorkingSet) Said(BenchTopic topic)
    {
        (double LoopMilliseconds, long PeakWorkingSet)[] runs = said.TryGetValue(topic.Name, out var bag) ? bag.ToArray() : Array.Empty<(double, long)>();
        if (runs.Length == 0)
        {
            return (double.NaN, 0);
        }

        double[] loops = runs.Select(r => r.LoopMilliseconds).Order().ToArray();
        return (loops[loops.Length / 2], runs.Max(r => r.PeakWorkingSet));
    }

    private static string? FolderLibrary(string root) =>
        new[] { Path.Combine(root, Library), root }.FirstOrDefault(dir => File.Exists(Path.Combine(dir, "RosSocket.cs")));

    // git archive of the library alone, unpacked by .NET's tar reader: the files as ROS# committed them.
    private static async Task<string?> ExportAsync(string repository, string commit, string into)
    {
        string tar = into + ".tar";
        Directory.CreateDirectory(Path.GetDirectoryName(into)!);
        if (await GitAsync(repository, "archive", "--format=tar", "--output=" + tar, commit, Library) is not { ExitCode: 0 })
        {
            return $"git archive of {Library} at {commit} in {repository} failed";
        }

        string partial = into + ".partial";
        if (Directory.Exists(partial))
        {
            Directory.Delete(partial, recursive: true);
        }

        Directory.CreateDirectory(partial);
        await TarFile.ExtractToDirectoryAsync(tar, partial, overwriteFiles: true);
        File.Delete(tar);
        Directory.Move(partial, into);
        return null;
    }

    private static async Task<string?> BuildAsync(string library, string build)
    {
        Directory.CreateDirectory(build);
        foreach (string file in new[] { "Peer.cs", "RosSharpPeer.csproj" })
        {
            File.Copy(Path.Combine(Template, file), Path.Combine(build, file), overwrite: true);
        }

        // Empty files stop MSBuild from looking further up for a Directory.Build.* of someone else's.
        await File.WriteAllTextAsync(Path.Combine(build, "Directory.Build.props"), "<Project />\n");
        await File.WriteAllTextAsync(Path.Combine(build, "Directory.Build.targets"), "<Project />\n");

        // A build of its own: none of the MSBuild variables this program may have inherited from `dotnet run`, and no build servers left behind.
        var environment = Environment.GetEnvironmentVariables().Keys.Cast<string>()
            .Where(name => name.StartsWith("MSBUILD", StringComparison.OrdinalIgnoreCase))
            .ToDictionary(name => name, _ => (string?)null);
        environment["MSBUILDDISABLENODEREUSE"] = "1";
        environment["DOTNET_CLI_TELEMETRY_OPTOUT"] = "1";
        environment["DOTNET_NOLOGO"] = "1";
        (int ExitCode, string Output)? built = await PeerProcess.RunToEndAsync(
            Dotnet,
            build,
            TimeSpan.FromMinutes(5),
            new[] { "build", "RosSharpPeer.csproj", "-c", "Release", "-o", "out", "-p:RosSharpSource=" + library, "--disable-build-servers", "-nologo", "-v:q" },
            environment);
        return built switch
        {
            null => Dotnet + " cannot be started",
            { ExitCode: 0 } => null,
            { Output: var output } => string.Join(" ", output.Split('\n').Where(l => l.Contains("error", StringComparison.OrdinalIgnoreCase)).Distinct().Take(3)).Trim(),
        };
    }

    private static string Version(string library)
    {
        string csproj = Path.Combine(library, "RosBridgeClient.csproj");
        Match version = File.Exists(csproj) ? Regex.Match(File.ReadAllText(csproj), "<Version>([^<]+)</Version>") : Match.Empty;
        return version.Success ? version.Groups[1].Value : "(version unknown)";
    }

    private static Task<(int ExitCode, string Output)?> GitAsync(string repository, params string[] args) =>
        PeerProcess.RunToEndAsync("git", Path.GetTempPath(), TimeSpan.FromMinutes(1), new[] { "-C", repository }.Concat(args));

    private static string Hash(string text) => Convert.ToHexString(SHA256.HashData(Encoding.UTF8.GetBytes(text)))[..12].ToLowerInvariant();

    private static void Progress(string step) => Console.Error.WriteLine($"[{DateTime.Now:HH:mm:ss}] {step}");
}

namespace RosSharp.Tests.Interop;

using System;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Text.Json;
using System.Threading.Tasks;
using Xunit;

/// <summary>
/// Node.js and the roslibjs install the interop tests need. Either is missing, a test fails with
/// a message saying what to install: these tests must never pass by being skipped.
/// </summary>
internal static class NodeRuntime
{
    /// <summary>The roslibjs version package-lock.json pins; the tests are about that one.</summary>
    public const string RoslibVersion = "2.1.0";

    private const int MinimumMajorVersion = 20;

    private static readonly Lazy<Task<string>> Executable = new(FindAsync);

    /// <summary>Tests/Interop of the checkout this test assembly was built from (the build ran npm ci there).</summary>
    public static string InteropDirectory { get; } =
        typeof(NodeRuntime).Assembly.GetCustomAttributes<AssemblyMetadataAttribute>().Single(a => a.Key == "RosSharp.InteropDirectory").Value!;

    /// <summary>The path of <c>node</c>, once it and roslibjs have been found fit; otherwise the test fails here.</summary>
    public static async Task<string> RequireAsync()
    {
        try
        {
            return await Executable.Value;
        }
        catch (InvalidOperationException e)
        {
            Assert.Fail(e.Message);
            throw;
        }
    }

    private static async Task<string> FindAsync()
    {
        string name = OperatingSystem.IsWindows() ? "node.exe" : "node";
        string? node = (Environment.GetEnvironmentVariable("PATH") ?? "")
            .Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries)
            .Select(directory => Path.Combine(directory, name))
            .FirstOrDefault(File.Exists);
        const string install = "install Node.js 20 or later with npm (Debian: apt-get install nodejs npm), then build again so the test project runs npm ci in Tests/Interop";
        if (node is null)
        {
            throw new InvalidOperationException($"Node.js ('{name}') was not found on PATH. The interop tests run roslibjs under Node.js: {install}.");
        }

        (int exit, string output, string error) = await ChildProcess.RunToEndAsync(node, new[] { "--version" }, TimeSpan.FromSeconds(20));
        string version = output.Trim();
        if (exit != 0 || !int.TryParse(version.TrimStart('v').Split('.')[0], out int major))
        {
            throw new InvalidOperationException($"'{node} --version' failed ({exit}): {output}{error}");
        }

        if (major < MinimumMajorVersion)
        {
            throw new InvalidOperationException($"Node.js {version} at {node} is too old for roslibjs {RoslibVersion}: {install}.");
        }

        string package = Path.Combine(InteropDirectory, "node_modules", "roslib", "package.json");
        if (!File.Exists(package))
        {
            throw new InvalidOperationException($"roslibjs is not installed in {InteropDirectory}: the test project's build runs npm ci there, and did not (was npm missing? the build's output says). Build again with Node.js 20 or later and npm on PATH.");
        }

        using JsonDocument manifest = JsonDocument.Parse(await File.ReadAllTextAsync(package));
        string? installed = manifest.RootElement.GetProperty("version").GetString();
        if (installed != RoslibVersion)
        {
            throw new InvalidOperationException($"roslibjs {installed} is installed in {InteropDirectory}, not {RoslibVersion}: build again so npm ci installs what package-lock.json pins.");
        }

        return node;
    }
}

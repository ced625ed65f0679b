namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.IO;
using System.Linq;
using System.Threading.Tasks;

/// <summary>roslibjs 2.1.0's publish loop (Benchmarks/roslibjs/pubsub.mjs) through our bridge, to a <see cref="CountingSubscriber"/>.</summary>
public static class RoslibjsThroughput
{
    /// <summary>Where pubsub.mjs and its packages are.</summary>
    internal static readonly string Folder = Path.Combine(RepositoryPaths.Benchmarks, "roslibjs");

    /// <summary>Why roslibjs cannot run here, or null when it can (installing its packages with <c>npm ci</c> if needed).</summary>
    public static async Task<string?> PrepareAsync()
    {
        if (await PeerProcess.RunToEndAsync("node", Folder, TimeSpan.FromSeconds(20), new[] { "--version" }) is not { ExitCode: 0 })
        {
            return "not run: node missing";
        }

        if (Directory.Exists(Path.Combine(Folder, "node_modules", "roslib")))
        {
            return null;
        }

        Console.Error.WriteLine("roslibjs: npm ci in " + Folder);
        (int ExitCode, string Output)? ci = await PeerProcess.RunToEndAsync("npm", Folder, TimeSpan.FromMinutes(2), new[] { "ci", "--no-audit", "--no-fund" });
        return ci is { ExitCode: 0 } ? null : "not run: npm ci failed: " + (ci?.Output.Trim() ?? "npm missing");
    }

    /// <summary>One run of <paramref name="topic"/>'s messages of <paramref name="bytes"/>.</summary>
    /// <param name="clientOnly">
    /// Through the <see cref="FrameForwarder"/> instead of our bridge: roslibjs's own publishing
    /// ceiling on this machine, without any bridge's parse and checks.
    /// </param>
    public static Task<LoopResult> RunAsync(BenchTopic topic, int bytes, int warmup, int count, bool clientOnly = false) =>
        PeerProcess.ThroughputAsync("roslibjs", topic, bytes, warmup, count, args => PeerProcess.Start("node", Folder, new[] { "pubsub.mjs" }.Concat(args)), clientOnly: clientOnly);
}

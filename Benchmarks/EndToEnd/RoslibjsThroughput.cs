namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;

/// <summary>roslibjs 2.1.0's publish loop (Benchmarks/roslibjs/pubsub.mjs) through our bridge, to a <see cref="CountingSubscriber"/>.</summary>
public static class RoslibjsThroughput
{
    private static readonly string Folder = Path.Combine(RepositoryPaths.Benchmarks, "roslibjs");

    /// <summary>Why roslibjs cannot run here, or null when it can (installing its packages with <c>npm ci</c> if needed).</summary>
    public static async Task<string?> PrepareAsync()
    {
        if (await RunAsync("node", Folder, TimeSpan.FromSeconds(20), "--version") is not { ExitCode: 0 })
        {
            return "not run: node missing";
        }

        if (Directory.Exists(Path.Combine(Folder, "node_modules", "roslib")))
        {
            return null;
        }

        Console.Error.WriteLine("roslibjs: npm ci in " + Folder);
        (int ExitCode, string Output)? ci = await RunAsync("npm", Folder, TimeSpan.FromMinutes(2), "ci", "--no-audit", "--no-fund");
        return ci is { ExitCode: 0 } ? null : "not run: npm ci failed: " + (ci?.Output.Trim() ?? "npm missing");
    }

    /// <summary>One run of <paramref name="topic"/>'s messages of <paramref name="bytes"/>.</summary>
    public static async Task<LoopResult> RunAsync(BenchTopic topic, int bytes, int warmup, int count)
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        await using CountingSubscriber subscriber = await CountingSubscriber.ConnectAsync(new Uri(bridge.Uri, "/sub"), CountingSubscriber.Subscribe(topic.Name, topic.Type));
        await SubscriptionProbe.UntilSubscribedAsync(bridge.Uri, subscriber, topic.Name, topic.Type, topic.Probe);
        string kind = topic == BenchTopic.Images ? "image" : "string";
        Process? node = null;
        try
        {
            LoopResult result = await PublishLoop.RunAsync(subscriber.CountWith, warmup, count, async total =>
            {
                node = Start("node", Folder, "pubsub.mjs", new Uri(bridge.Uri, "/pub").ToString(), topic.Name, kind, Invariant(bytes), Invariant(total));
                // Its one line comes once every publish call has returned; what it says it sent is what is counted.
                string? line = await node.StandardOutput.ReadLineAsync().WaitAsync(Workload.Timeout);
                if (line is null)
                {
                    throw new InvalidOperationException("roslibjs run failed: " + await node.StandardError.ReadToEndAsync());
                }

                using JsonDocument said = JsonDocument.Parse(line);
                return said.RootElement.GetProperty("sent").GetInt32();
            });
            return result with { DroppedByBridge = RosSocketThroughput.DroppedBy(bridge) };
        }
        finally
        {
            if (node is not null)
            {
                node.Kill(entireProcessTree: true);
                await node.WaitForExitAsync();
                node.Dispose();
            }
        }
    }

    private static string Invariant(int value) => value.ToString(CultureInfo.InvariantCulture);

    private static Process Start(string program, string directory, params string[] args)
    {
        var start = new ProcessStartInfo(program)
        {
            WorkingDirectory = directory,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        foreach (string arg in args)
        {
            start.ArgumentList.Add(arg);
        }

        return Process.Start(start)!;
    }

    private static async Task<(int ExitCode, string Output)?> RunAsync(string program, string directory, TimeSpan timeout, params string[] args)
    {
        Process process;
        try
        {
            process = Start(program, directory, args);
        }
        catch (System.ComponentModel.Win32Exception)
        {
            return null;
        }

        using (process)
        {
            Task<string> output = process.StandardOutput.ReadToEndAsync();
            Task<string> errors = process.StandardError.ReadToEndAsync();
            try
            {
                await process.WaitForExitAsync().WaitAsync(timeout);
            }
            catch (TimeoutException)
            {
                process.Kill(entireProcessTree: true);
                return (-1, $"{program} timed out after {timeout.TotalSeconds} s");
            }

            return (process.ExitCode, await output + await errors);
        }
    }
}

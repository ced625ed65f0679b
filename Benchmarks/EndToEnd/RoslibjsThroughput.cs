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
    /// <summary>Where pubsub.mjs and its packages are.</summary>
    internal static readonly string Folder = Path.Combine(RepositoryPaths.Benchmarks, "roslibjs");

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
    /// <param name="clientOnly">
    /// Through the <see cref="FrameForwarder"/> instead of our bridge: roslibjs's own publishing
    /// ceiling on this machine, without any bridge's parse and checks.
    /// </param>
    public static async Task<LoopResult> RunAsync(BenchTopic topic, int bytes, int warmup, int count, bool clientOnly = false)
    {
        await using RosBridgeServer? bridge = clientOnly ? null : await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        await using FrameForwarder? forwarder = clientOnly ? await FrameForwarder.StartAsync() : null;
        Uri uri = bridge?.Uri ?? forwarder!.Uri;
        // Through the forwarder the subscriber also sees roslibjs's advertise: count its publishes only.
        await using CountingSubscriber subscriber = await CountingSubscriber.ConnectAsync(
            new Uri(uri, "/sub"), clientOnly ? null : CountingSubscriber.Subscribe(topic.Name, topic.Type), clientOnly ? RosSocketThroughput.PublishMark : null);
        if (bridge is not null)
        {
            await SubscriptionProbe.UntilSubscribedAsync(bridge.Uri, subscriber, topic.Name, topic.Type, topic.Probe);
        }

        string kind = topic == BenchTopic.Images ? "image" : "string";
        RoslibjsPublisher? node = null;
        try
        {
            LoopResult result = await PublishLoop.RunAsync(subscriber.CountWith, warmup, count, async total =>
            {
                // What it says it sent, once every publish call has returned, is what is counted.
                (node, int sent) = await RoslibjsPublisher.PublishAsync(new Uri(uri, "/pub"), topic.Name, kind, bytes, total);
                return sent;
            });
            return result with { DroppedByBridge = bridge is null ? 0 : RosSocketThroughput.DroppedBy(bridge) };
        }
        finally
        {
            if (node is not null)
            {
                await node.DisposeAsync();
            }
        }
    }

    /// <summary>Starts <paramref name="program"/> in <paramref name="directory"/> with its output read by the caller.</summary>
    internal static Process Start(string program, string directory, params string[] args)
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

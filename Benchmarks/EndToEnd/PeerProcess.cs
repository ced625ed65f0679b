namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;

/// <summary>
/// A peer client's publish loop run as a process of its own (roslibjs on Node, ROS# built from its
/// source), through our bridge to a <see cref="CountingSubscriber"/>. Every peer program takes
/// <c>&lt;ws-uri&gt; &lt;topic&gt; &lt;string|image&gt; &lt;bytes&gt; &lt;total&gt;</c>, prints one JSON line
/// <c>{"sent": total, ...}</c> once its publish calls have returned and stays connected until ended.
/// </summary>
public static class PeerProcess
{
    /// <summary>
    /// One run of <paramref name="topic"/>'s messages of <paramref name="bytes"/> by the peer that
    /// <paramref name="start"/> starts (given its arguments); <paramref name="said"/>, if given, sees its line.
    /// </summary>
    /// <param name="clientOnly">Through the <see cref="FrameForwarder"/> instead of our bridge: the peer's own publishing ceiling.</param>
    public static async Task<LoopResult> ThroughputAsync(string peer, BenchTopic topic, int bytes, int warmup, int count, Func<string[], Process> start, Action<JsonElement>? said = null, bool clientOnly = false)
    {
        await using RosBridgeServer? bridge = clientOnly ? null : await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        await using FrameForwarder? forwarder = clientOnly ? await FrameForwarder.StartAsync() : null;
        Uri uri = bridge?.Uri ?? forwarder!.Uri;
        // Through the forwarder the subscriber also sees the peer's advertise: count its publishes only.
        await using CountingSubscriber subscriber = await CountingSubscriber.ConnectAsync(
            new Uri(uri, "/sub"), clientOnly ? null : CountingSubscriber.Subscribe(topic.Name, topic.Type), clientOnly ? RosSocketThroughput.PublishMark : null);
        if (bridge is not null)
        {
            await SubscriptionProbe.UntilSubscribedAsync(bridge.Uri, subscriber, topic.Name, topic.Type, topic.Probe);
        }

        string kind = topic == BenchTopic.Images ? "image" : "string";
        Process? process = null;
        try
        {
            LoopResult result = await PublishLoop.RunAsync(subscriber.CountWith, warmup, count, async total =>
            {
                process = start(new[] { new Uri(uri, "/pub").ToString(), topic.Name, kind, Invariant(bytes), Invariant(total) });
                // Its one line comes once every publish call has returned; what it says it sent is what is counted.
                string? line = await process.StandardOutput.ReadLineAsync().WaitAsync(Workload.Timeout);
                if (line is null)
                {
                    throw new InvalidOperationException($"{peer} run failed: " + await process.StandardError.ReadToEndAsync());
                }

                using JsonDocument document = JsonDocument.Parse(line);
                said?.Invoke(document.RootElement);
                return document.RootElement.GetProperty("sent").GetInt32();
            });
            return result with { DroppedByBridge = bridge is null ? 0 : RosSocketThroughput.DroppedBy(bridge) };
        }
        finally
        {
            if (process is not null)
            {
                process.Kill(entireProcessTree: true);
                await process.WaitForExitAsync();
                process.Dispose();
            }
        }
    }

    /// <summary>Starts <paramref name="program"/> in <paramref name="directory"/>, its output read by the caller.</summary>
    public static Process Start(string program, string directory, IEnumerable<string> args, IReadOnlyDictionary<string, string?>? environment = null)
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

        // A null value removes the variable.
        foreach ((string name, string? value) in environment ?? new Dictionary<string, string?>())
        {
            if (value is null)
            {
                start.Environment.Remove(name);
            }
            else
            {
                start.Environment[name] = value;
            }
        }

        return Process.Start(start)!;
    }

    /// <summary>Runs <paramref name="program"/> to its end, at most <paramref name="timeout"/>: its exit code and output, or null when it cannot be started.</summary>
    public static async Task<(int ExitCode, string Output)?> RunToEndAsync(string program, string directory, TimeSpan timeout, IEnumerable<string> args, IReadOnlyDictionary<string, string?>? environment = null)
    {
        Process process;
        try
        {
            process = Start(program, directory, args, environment);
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

    private static string Invariant(int value) => value.ToString(CultureInfo.InvariantCulture);
}

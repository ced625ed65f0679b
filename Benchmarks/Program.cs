namespace RosSharp.Benchmarks;

using System;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Threading.Tasks;
using BenchmarkDotNet.Configs;
using BenchmarkDotNet.Jobs;
using BenchmarkDotNet.Running;
using BenchmarkDotNet.Toolchains.InProcess.Emit;
using RosSharp.Benchmarks.EndToEnd;
using RosSharp.Benchmarks.Leak;
using RosSharp.Benchmarks.Micro;

/// <summary>
/// <c>micro</c>: BenchmarkDotNet serializer benchmarks (envelopes, and large sensor messages against a System.Text.Json baseline). <c>e2e [--quick] [--output file] [--rossharp-source dir]</c>: the
/// end-to-end table. <c>compression [--quick]</c>: its cbor-vs-JSON row alone. <c>publish-memory</c>: its
/// plain-Publish-loop memory row alone (run in a child, <c>publish-loop</c>). <c>goals [--dialect ros1|ros2|both] [--quick]</c>: the
/// concurrent-goal rows alone (each in a child, <c>goal-row</c>). <c>publish-frame [--quick]</c>: one publish's frame (and one receive) per serializer, time and allocations. <c>leak [--quick]</c>: many publishes and goals, memory before and after.
/// <c>real-bridge [--uri ws://…] [--quick] [--both-serializers] [--bridge-pid PID] [--rospy PYTHON] [--only socket,frames,rospy,ours,roslibjs] [--output file]</c>: throughput through a real rosbridge (never in CI), to results/real-ros1.md.
/// </summary>
public static class Program
{
    public static async Task<int> Main(string[] args)
    {
        string mode = args.FirstOrDefault() ?? "";
        bool quick = args.Contains("--quick");
        switch (mode)
        {
            case "micro":
                // A short job: enough for allocations (exact) and a stable-enough mean on a shared machine.
                // In process: no generated project to build, so it runs wherever this program runs.
                IConfig config = DefaultConfig.Instance.AddJob(Job.ShortRun.WithToolchain(InProcessEmitToolchain.Instance).WithId("short-inprocess"));
                // Both classes; BenchmarkDotNet's --filter picks among them (for example --filter '*LargeMessage*').
                BenchmarkRunner.Run(new[] { typeof(SerializerBenchmarks), typeof(LargeMessageBenchmarks) }, config, args.Skip(1).ToArray());
                return 0;
            case "e2e":
                return await EndToEndAsync(
                    quick,
                    OptionValue(args, "--output") ?? Path.Combine(RepositoryPaths.Benchmarks, "results", "latest.md"),
                    OptionValue(args, "--rossharp-source") ?? Environment.GetEnvironmentVariable(RosSharpPeer.SourceVariable));
            case "compression":
                // One row alone, printed, not written to results/latest.md.
                var clock = Stopwatch.StartNew();
                ResultTable rows = await EndToEndRun.CompressionOnlyAsync(quick ? Workload.Quick : Workload.Full);
                Console.WriteLine(rows.ToMarkdown("dotnet run -c Release --project Benchmarks -- compression" + (quick ? " --quick" : ""), clock.Elapsed));
                return 0;
            case "publish-memory":
                var started = Stopwatch.StartNew();
                var single = new ResultTable();
                single.Add(await EndToEndRun.PublishLoopRowAsync());
                Console.WriteLine(single.ToMarkdown("dotnet run -c Release --project Benchmarks -- publish-memory", started.Elapsed));
                return 0;
            case PublishLoopMemory.Mode:
                return await PublishLoopMemory.ChildAsync(args);
            case GoalRowProcess.Mode:
                return await GoalRowProcess.ChildAsync(args);
            case "goals":
                // The concurrent-goal rows alone (ROS 1, ROS 2 or both), printed, not written to results/latest.md.
                var goalsClock = Stopwatch.StartNew();
                string dialect = OptionValue(args, "--dialect") ?? "both";
                ResultTable goalRows = await EndToEndRun.ConcurrentGoalsOnlyAsync(quick ? Workload.Quick : Workload.Full, dialect);
                Console.WriteLine(goalRows.ToMarkdown($"dotnet run -c Release --project Benchmarks -- goals --dialect {dialect}" + (quick ? " --quick" : ""), goalsClock.Elapsed));
                return goalRows.CorrectnessPassed ? 0 : 1;
            case RealBridgeRun.Mode:
                // Against a real rosbridge given by URI, never in CI; written to results/real-ros1.md, not latest.md.
                return await RealBridgeAsync(
                    new Uri(OptionValue(args, "--uri") ?? "ws://127.0.0.1:9090"),
                    quick,
                    args.Contains("--both-serializers"),
                    OptionValue(args, "--bridge-pid") is string pid ? int.Parse(pid, System.Globalization.CultureInfo.InvariantCulture) : null,
                    OptionValue(args, "--rospy"),
                    OptionValue(args, "--only")?.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries),
                    OptionValue(args, "--output") ?? Path.Combine(RepositoryPaths.Benchmarks, "results", "real-ros1.md"));
            case PublishFrameCost.Mode:
                return PublishFrameCost.Run(quick);
            case "leak":
                return await LeakCheck.RunAsync(quick ? LeakCheck.Quick : LeakCheck.Full);
            default:
                Console.Error.WriteLine("usage: Benchmarks micro [BenchmarkDotNet options] | e2e [--quick] [--output file] [--rossharp-source dir] | compression [--quick] | publish-memory | goals [--dialect ros1|ros2|both] [--quick] | publish-frame [--quick] | leak [--quick] | real-bridge [--uri ws://127.0.0.1:9090] [--quick] [--both-serializers] [--bridge-pid PID] [--rospy PYTHON] [--only socket,frames,rospy,ours,roslibjs] [--output file]");
                return 2;
        }
    }

    private static async Task<int> EndToEndAsync(bool quick, string output, string? rosSharpSource)
    {
        var clock = Stopwatch.StartNew();
        ResultTable table = await EndToEndRun.RunAsync(quick ? Workload.Quick : Workload.Full, rosSharpSource);
        string markdown = table.ToMarkdown("dotnet run -c Release --project Benchmarks -- e2e" + (quick ? " --quick" : "") + (rosSharpSource is null ? "" : " --rossharp-source " + rosSharpSource), clock.Elapsed);
        Console.WriteLine(markdown);
        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(output))!);
        await File.WriteAllTextAsync(output, markdown);
        Console.Error.WriteLine("Wrote " + output);
        return table.CorrectnessPassed ? 0 : 1;
    }

    private static async Task<int> RealBridgeAsync(Uri uri, bool quick, bool bothSerializers, int? bridgePid, string? rospy, string[]? only, string output)
    {
        string command = $"dotnet run -c Release --project Benchmarks -- {RealBridgeRun.Mode} --uri {uri}" + (quick ? " --quick" : "") + (bothSerializers ? " --both-serializers" : "") + (bridgePid is null ? "" : " --bridge-pid PID") + (rospy is null ? "" : " --rospy " + rospy) + (only is null ? "" : " --only " + string.Join(',', only));
        string loadBefore = RealBridgeRun.LoadAverage();
        var clock = Stopwatch.StartNew();
        ResultTable table = await RealBridgeRun.RunAsync(uri, (quick ? RealBridgeWorkload.Quick : RealBridgeWorkload.Default) with { BothSerializers = bothSerializers }, bridgePid, rospy, only);
        string markdown = RealBridgeRun.ToMarkdown(table, command, clock.Elapsed, uri, loadBefore, RealBridgeRun.LoadAverage());
        Console.WriteLine(markdown);
        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(output))!);
        await File.WriteAllTextAsync(output, markdown);
        Console.Error.WriteLine("Wrote " + output);
        return 0;
    }

    private static string? OptionValue(string[] args, string name)
    {
        int at = Array.IndexOf(args, name);
        return at >= 0 && at + 1 < args.Length ? args[at + 1] : null;
    }
}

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
/// <c>micro</c>: BenchmarkDotNet serializer benchmarks (envelopes, and large sensor messages against a System.Text.Json baseline). <c>e2e [--quick] [--output file]</c>: the
/// end-to-end table. <c>compression [--quick]</c>: its cbor-vs-JSON row alone. <c>publish-memory</c>: its
/// plain-Publish-loop memory row alone (run in a child, <c>publish-loop</c>). <c>goals [--dialect ros1|ros2|both] [--quick]</c>: the
/// concurrent-goal rows alone (each in a child, <c>goal-row</c>). <c>publish-frame [--quick]</c>: one publish's frame (and one receive) per serializer, time and allocations. <c>leak [--quick]</c>: many publishes and goals, memory before and after.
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
                return await EndToEndAsync(quick, OptionValue(args, "--output") ?? Path.Combine(RepositoryPaths.Benchmarks, "results", "latest.md"));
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
            case PublishFrameCost.Mode:
                return PublishFrameCost.Run(quick);
            case "leak":
                return await LeakCheck.RunAsync(quick ? LeakCheck.Quick : LeakCheck.Full);
            default:
                Console.Error.WriteLine("usage: Benchmarks micro [BenchmarkDotNet options] | e2e [--quick] [--output file] | compression [--quick] | publish-memory | goals [--dialect ros1|ros2|both] [--quick] | publish-frame [--quick] | leak [--quick]");
                return 2;
        }
    }

    private static async Task<int> EndToEndAsync(bool quick, string output)
    {
        var clock = Stopwatch.StartNew();
        ResultTable table = await EndToEndRun.RunAsync(quick ? Workload.Quick : Workload.Full);
        string markdown = table.ToMarkdown("dotnet run -c Release --project Benchmarks -- e2e" + (quick ? " --quick" : ""), clock.Elapsed);
        Console.WriteLine(markdown);
        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(output))!);
        await File.WriteAllTextAsync(output, markdown);
        Console.Error.WriteLine("Wrote " + output);
        return table.CorrectnessPassed ? 0 : 1;
    }

    private static string? OptionValue(string[] args, string name)
    {
        int at = Array.IndexOf(args, name);
        return at >= 0 && at + 1 < args.Length ? args[at + 1] : null;
    }
}

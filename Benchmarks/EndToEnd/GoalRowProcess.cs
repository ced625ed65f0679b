namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// One concurrent-goal row in a process of its own (bridge, server and client in it, as in the
/// table's other rows), so its peak working set is that row's alone and not what an earlier row left.
/// </summary>
public static class GoalRowProcess
{
    /// <summary>The child's command-line mode: <c>goal-row ros1|ros2 goals</c>.</summary>
    public const string Mode = "goal-row";

    /// <summary>Runs <paramref name="goals"/> concurrent goals of <paramref name="dialect"/> in a child process.</summary>
    public static async Task<ConcurrentResult> RunAsync(string dialect, int goals)
    {
        using var child = new Process
        {
            StartInfo = new ProcessStartInfo(Environment.ProcessPath!, $"{PublishLoopMemory.Self()}{Mode} {dialect} {goals.ToString(CultureInfo.InvariantCulture)}")
            {
                RedirectStandardOutput = true,
                UseShellExecute = false,
            },
        };
        child.Start();
        using var limit = new CancellationTokenSource(Workload.Timeout * 2);
        string output = await child.StandardOutput.ReadToEndAsync(limit.Token);
        await child.WaitForExitAsync(limit.Token);
        string[] fields = output.Trim().Split('\n')[^1].Split(' ');
        if (child.ExitCode != 0 || fields.Length != 5)
        {
            throw new InvalidOperationException($"the {dialect} goal row's process failed ({child.ExitCode}): {output}");
        }

        return new ConcurrentResult(
            int.Parse(fields[0], CultureInfo.InvariantCulture),
            TimeSpan.FromSeconds(double.Parse(fields[1], CultureInfo.InvariantCulture)),
            long.Parse(fields[2], CultureInfo.InvariantCulture),
            int.Parse(fields[3], CultureInfo.InvariantCulture),
            int.Parse(fields[4], CultureInfo.InvariantCulture));
    }

    /// <summary>The child: one session, the goals, one line of numbers on standard output.</summary>
    public static async Task<int> ChildAsync(string[] args)
    {
        string dialect = args[1];
        int goals = int.Parse(args[2], CultureInfo.InvariantCulture);
        await using FibonacciSession session = dialect == "ros1"
            ? await FibonacciSession.Ros1Async(MicrosoftSerializer.Instance)
            : await FibonacciSession.Ros2Async(MicrosoftSerializer.Instance);
        ConcurrentResult r = await GoalRuns.ConcurrentAsync(session.Send, goals);
        foreach ((string how, int count) in session.Failures)
        {
            Console.Error.WriteLine($"{dialect}: {count} goals ended {how}");
        }

        // On standard error, which the parent passes through: the row's whole process (bridge,
        // server and client) allocated this much, for comparing the receive path's garbage.
        Console.Error.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{dialect} goal row: {GC.GetTotalAllocatedBytes(precise: true) / 1048576.0:0.0} MB allocated in the process"));
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{r.Goals} {r.Wall.TotalSeconds:R} {r.PeakWorkingSet} {r.Lost} {r.Wrong}"));
        return 0;
    }
}

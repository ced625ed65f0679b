namespace RosSharp.Benchmarks.Leak;

using System;
using System.Diagnostics;
using System.Globalization;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.Benchmarks.EndToEnd;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Many publishes then many goals through one bridge and one set of sockets, with memory measured
/// after a warm-up and at the end, each after a full collection: what is still held at the end
/// and was not at the start is a leak.
/// </summary>
public static class LeakCheck
{
    public static (int Publishes, int Goals) Full { get; } = (1_000_000, 100_000);

    public static (int Publishes, int Goals) Quick { get; } = (100_000, 5_000);

    public static async Task<int> RunAsync((int Publishes, int Goals) work)
    {
        const int Batch = 100;
        // Warm up both paths so the baseline includes JIT, pools and caches, which a leak is not.
        Console.Error.WriteLine("warming up");
        await RosSocketThroughput.StringsAsync(MicrosoftSerializer.Instance, Workload.SmallBytes, 1_000, 10_000);
        await using FibonacciSession session = await FibonacciSession.Ros2Async(MicrosoftSerializer.Instance);
        await GoalBatchesAsync(session, 1_000, Batch);
        Snapshot before = Snapshot.Take();

        Console.Error.WriteLine("measuring");
        var clock = Stopwatch.StartNew();
        LoopResult publishes = await RosSocketThroughput.StringsAsync(MicrosoftSerializer.Instance, Workload.SmallBytes, 1, work.Publishes);
        Console.WriteLine(Invariant($"{work.Publishes} publishes of 64 B through the bridge: {publishes.PerSecond:0} msg/s; {publishes.Counts()}"));
        int failed = await GoalBatchesAsync(session, work.Goals, Batch);
        Console.WriteLine(Invariant($"{work.Goals} ROS 2 goals in batches of {Batch}: {failed} lost or wrong, {clock.Elapsed.TotalSeconds:0.0} s in all"));
        Snapshot after = Snapshot.Take();

        Console.WriteLine("| | working set | GC heap | gen0 / gen1 / gen2 collections |");
        Console.WriteLine("|---|---|---|---|");
        Console.WriteLine(before.Row("before"));
        Console.WriteLine(after.Row("after"));
        double heapGrowth = (double)(after.Heap - before.Heap) / before.Heap;
        double setGrowth = (double)(after.WorkingSet - before.WorkingSet) / before.WorkingSet;
        bool returned = heapGrowth <= 0.10;
        Console.WriteLine(Invariant($"GC heap {heapGrowth:+0.0%;-0.0%} and working set {setGrowth:+0.0%;-0.0%} against the start: memory {(returned ? "returned" : "did NOT return")} to within 10% of the start (judged on the GC heap; the working set also keeps freed pages the runtime has not given back)."));
        return returned && failed == 0 ? 0 : 1;
    }

    private static async Task<int> GoalBatchesAsync(FibonacciSession session, int goals, int batch)
    {
        int failed = 0;
        for (int done = 0; done < goals; done += batch)
        {
            ConcurrentResult r = await GoalRuns.ConcurrentAsync(session.Send, Math.Min(batch, goals - done));
            failed += r.Lost + r.Wrong;
        }

        return failed;
    }

    private static string Invariant(FormattableString text) => text.ToString(CultureInfo.InvariantCulture);

    private sealed record Snapshot(long WorkingSet, long Heap, int Gen0, int Gen1, int Gen2)
    {
        public static Snapshot Take()
        {
            GC.Collect(GC.MaxGeneration, GCCollectionMode.Forced, blocking: true, compacting: true);
            GC.WaitForPendingFinalizers();
            GC.Collect(GC.MaxGeneration, GCCollectionMode.Forced, blocking: true, compacting: true);
            using Process self = Process.GetCurrentProcess();
            return new Snapshot(self.WorkingSet64, GC.GetTotalMemory(false), GC.CollectionCount(0), GC.CollectionCount(1), GC.CollectionCount(2));
        }

        public string Row(string name) =>
            Invariant($"| {name} | {WorkingSet / 1048576.0:0.0} MB | {Heap / 1048576.0:0.0} MB | {Gen0} / {Gen1} / {Gen2} |");
    }
}

namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Collections.Generic;
using System.Globalization;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>Every end-to-end row, each beside its baselines measured in the same process run.</summary>
public static class EndToEndRun
{
    private const double MB = 1024 * 1024;

    /// <param name="rosSharpSource">Where ROS#'s source is, to measure it as a peer (see <see cref="RosSharpPeer.PrepareAsync"/>); without it its rows say why not.</param>
    public static async Task<ResultTable> RunAsync(Workload work, string? rosSharpSource = null)
    {
        var table = new ResultTable();
        ISerializer[] serializers = { MicrosoftSerializer.Instance, NewtonsoftSerializer.Instance };
        var rates = new Dictionary<string, (double Small, double Large)>();

        string? roslibjsMissing = await RoslibjsThroughput.PrepareAsync();
        (RosSharpPeer? rossharp, string? rossharpMissing) = await RosSharpPeer.PrepareAsync(rosSharpSource);
        var runs = new List<(string, Func<Task<LoopResult>>)>();
        foreach (bool small in new[] { true, false })
        {
            (int bytes, int warmup, int count) = small ? (Workload.SmallBytes, work.SmallWarmup, work.SmallCount) : (Workload.LargeBytes, work.LargeWarmup, work.LargeCount);
            string size = small ? "small" : "large";
            runs.Add(("relay " + size, () => RelayThroughput.RunAsync(bytes, warmup, count)));
            if (roslibjsMissing is null)
            {
                runs.Add(("roslibjs " + size, () => RoslibjsThroughput.RunAsync(small ? BenchTopic.Strings : BenchTopic.Images, bytes, warmup, count)));
                // roslibjs's own publisher ceiling: the same loop through the raw forwarder, without the bridge.
                runs.Add(("roslibjs only " + size, () => RoslibjsThroughput.RunAsync(small ? BenchTopic.Strings : BenchTopic.Images, bytes, warmup, count, clientOnly: true)));
            }

            if (rossharp is not null)
            {
                runs.Add(("ROS# " + size, () => rossharp.RunAsync(small ? BenchTopic.Strings : BenchTopic.Images, bytes, warmup, count)));
            }

            foreach (ISerializer serializer in serializers)
            {
                runs.Add(($"{serializer.Name} {size}", () => small
                    ? RosSocketThroughput.StringsAsync(serializer, bytes, warmup, count)
                    : RosSocketThroughput.ImagesAsync(serializer, bytes, warmup, count)));
            }

            // Where the time goes: the same publishing socket through the raw forwarder, without the bridge.
            runs.Add(("client only " + size, () => small
                ? RosSocketThroughput.StringsAsync(MicrosoftSerializer.Instance, bytes, warmup, count, clientOnly: true)
                : RosSocketThroughput.ImagesAsync(MicrosoftSerializer.Instance, bytes, warmup, count, clientOnly: true)));
        }

        Dictionary<string, LoopResult> medians = await PublishLoop.MediansAsync(runs);
        LoopResult relaySmall = medians["relay small"], relayLarge = medians["relay large"];
        LoopResult? jsSmall = medians.GetValueOrDefault("roslibjs small"), jsLarge = medians.GetValueOrDefault("roslibjs large");
        LoopResult? rsSmall = medians.GetValueOrDefault("ROS# small"), rsLarge = medians.GetValueOrDefault("ROS# large");
        table.Add(LossRow("relay limit, 64 B text frames", PerSecond(relaySmall.PerSecond), relaySmall, 1, null));
        table.Add(LossRow("relay limit, 1 MB frames", MBps(relayLarge.PerSecond), relayLarge, 1, null));
        foreach (ISerializer serializer in serializers)
        {
            LoopResult small = medians[serializer.Name + " small"];
            LoopResult large = medians[serializer.Name + " large"];
            table.Add(ThroughputRow($"ours ({serializer.Name}), 64 B std_msgs/String", PerSecond(small.PerSecond), small, relaySmall, jsSmall, rsSmall, small: true));
            table.Add(ThroughputRow($"ours ({serializer.Name}), 1 MB sensor_msgs/Image", MBps(large.PerSecond), large, relayLarge, jsLarge, rsLarge, small: false));
            rates[serializer.Name] = (small.PerSecond, large.PerSecond);
            if (rossharp is not null && rsSmall is not null && rsLarge is not null)
            {
                table.Add(VersusRosSharpRow($"ours ({serializer.Name}) vs {rossharp.Label} (64 B / 1 MB)", (small, rsSmall), (large, rsLarge)));
            }
        }

        // The target: the Newtonsoft serializer at ≥ 0.5× System.Text.Json's rate, through the same bridge.
        (double stjSmall, double stjLarge) = rates[MicrosoftSerializer.Instance.Name];
        (double nsSmall, double nsLarge) = rates[NewtonsoftSerializer.Instance.Name];
        table.Add(new ResultRow(
            "ours, newtonsoft vs microsoft (64 B / 1 MB)",
            Invariant($"{nsSmall / stjSmall:0.00}× / {nsLarge / stjLarge:0.00}×"),
            Target: "≥ 0.5× both",
            Met: nsSmall / stjSmall >= 0.5 && nsLarge / stjLarge >= 0.5));

        table.Add(await CompressionRowAsync(work, relayLarge.PerSecond));
        table.Add(await PublishLoopRowAsync());

        LoopResult clientSmall = medians["client only small"], clientLarge = medians["client only large"];
        table.Add(LossRow("diagnostic: our publishing socket (microsoft) through the raw forwarder, no bridge, 64 B", PerSecond(clientSmall.PerSecond), clientSmall, clientSmall.PerSecond / relaySmall.PerSecond, null));
        table.Add(LossRow("diagnostic: our publishing socket (microsoft) through the raw forwarder, no bridge, 1 MB", MBps(clientLarge.PerSecond), clientLarge, clientLarge.PerSecond / relayLarge.PerSecond, null));

        if (jsSmall is null || jsLarge is null)
        {
            table.Add(new ResultRow("roslibjs 2.1.0, 64 B std_msgs/String", roslibjsMissing!));
            table.Add(new ResultRow("roslibjs 2.1.0, 1 MB sensor_msgs/Image", roslibjsMissing!));
        }
        else
        {
            table.Add(LossRow("roslibjs 2.1.0, 64 B std_msgs/String", PerSecond(jsSmall.PerSecond), jsSmall, jsSmall.PerSecond / relaySmall.PerSecond, 1));
            table.Add(LossRow("roslibjs 2.1.0, 1 MB sensor_msgs/Image", MBps(jsLarge.PerSecond), jsLarge, jsLarge.PerSecond / relayLarge.PerSecond, 1));
            LoopResult jsOnlySmall = medians["roslibjs only small"], jsOnlyLarge = medians["roslibjs only large"];
            table.Add(LossRow("diagnostic: roslibjs 2.1.0's publisher through the raw forwarder, no bridge, 64 B", PerSecond(jsOnlySmall.PerSecond), jsOnlySmall, jsOnlySmall.PerSecond / relaySmall.PerSecond, jsOnlySmall.PerSecond / jsSmall.PerSecond));
            table.Add(LossRow("diagnostic: roslibjs 2.1.0's publisher through the raw forwarder, no bridge, 1 MB", MBps(jsOnlyLarge.PerSecond), jsOnlyLarge, jsOnlyLarge.PerSecond / relayLarge.PerSecond, jsOnlyLarge.PerSecond / jsLarge.PerSecond));
        }

        AddRosSharpRow(table, rossharp, rossharpMissing, BenchTopic.Strings, rsSmall, relaySmall, jsSmall, work.SmallCount);
        AddRosSharpRow(table, rossharp, rossharpMissing, BenchTopic.Images, rsLarge, relayLarge, jsLarge, work.LargeCount);

        Progress("ROS 2 actions");
        await using (FibonacciSession ros2 = await FibonacciSession.Ros2Async(MicrosoftSerializer.Instance))
        {
            LatencyResult latency = await GoalRuns.SequentialAsync(ros2.Send, work.SequentialGoals, warmup: Math.Min(200, work.SequentialGoals));
            AddLatency(table, "ROS 2", latency, withTargets: true);
            ReportFailures("ROS 2", ros2);
        }

        AddConcurrent(table, "ROS 2", await GoalRowProcess.RunAsync("ros2", work.ConcurrentGoals), TimeSpan.FromSeconds(10));

        Progress("ROS 1 actions");
        await using (FibonacciSession ros1 = await FibonacciSession.Ros1Async(MicrosoftSerializer.Instance))
        {
            LatencyResult latency = await GoalRuns.SequentialAsync(ros1.Send, work.Ros1Goals, warmup: Math.Min(100, work.Ros1Goals));
            AddLatency(table, "ROS 1", latency, withTargets: false);
            ReportFailures("ROS 1", ros1);
        }

        AddConcurrent(table, "ROS 1", await GoalRowProcess.RunAsync("ros1", work.Ros1Goals), Ros1ConcurrentLimit, Ros1ConcurrentPeakLimit);
        return table;
    }

    /// <summary>
    /// A 1 MiB image to a subscriber asking for cbor (the bridge sends the pixels as a CBOR byte
    /// string instead of base64 JSON) beside the same subscriber on JSON: three rounds of each,
    /// alternating, and the median of each, so a burst of load on a shared machine skews neither.
    /// </summary>
    public static async Task<ResultRow> CompressionRowAsync(Workload work, double relayLarge)
    {
        Progress("ours, cbor vs JSON");
        const int Rounds = 3;
        var jsonRounds = new LoopResult[Rounds];
        var cborRounds = new LoopResult[Rounds];
        for (int round = 0; round < Rounds; round++)
        {
            jsonRounds[round] = await RosSocketThroughput.ImagesToSocketAsync(MicrosoftSerializer.Instance, Workload.LargeBytes, work.LargeWarmup, work.LargeCount, compression: "none");
            cborRounds[round] = await RosSocketThroughput.ImagesToSocketAsync(MicrosoftSerializer.Instance, Workload.LargeBytes, work.LargeWarmup, work.LargeCount, compression: "cbor");
        }

        LoopResult json = LoopResult.Median(jsonRounds);
        LoopResult cbor = LoopResult.Median(cborRounds);
        return new ResultRow(
            "ours (microsoft), 1 MB sensor_msgs/Image, plain Publish loop to a RosSocket subscriber decoding cbor vs JSON (medians of 3)",
            Invariant($"{MBps(cbor.PerSecond)} vs {MBps(json.PerSecond)}: {cbor.PerSecond / json.PerSecond:0.00}×; cbor {cbor.Counts()}; JSON {json.Counts()}"),
            cbor.PerSecond / relayLarge,
            Target: "cbor ≥ 3× JSON, 0 lost",
            Met: cbor.PerSecond / json.PerSecond >= 3 && cbor.Lost + json.Lost == 0);
    }

    /// <summary>
    /// A plain <c>Publish</c> loop of 100 × 1 MiB images, no window, in a process of its own: its
    /// peak working set, which the bounded outgoing queue keeps under 100 MB, and what it dropped.
    /// </summary>
    public static async Task<ResultRow> PublishLoopRowAsync()
    {
        Progress("ours, plain Publish loop memory");
        const int Count = 100;
        PublishLoopMemory.Result r = await PublishLoopMemory.RunAsync(Count);
        return new ResultRow(
            $"ours (microsoft), publisher peak working set, {Count} × 1 MB sensor_msgs/Image, plain Publish loop, own process",
            Invariant($"{r.PeakWorkingSet / MB:0} MB in {r.Wall.TotalSeconds:0.0} s; dropped by the client {r.Dropped}, arrived {r.Arrived} of {Count}"),
            Target: "< 100 MB, none dropped by the client",
            Met: r.PeakWorkingSet < 100 * MB && r.Dropped == 0);
    }

    /// <summary>Only the concurrent-goal rows (<c>Benchmarks goals --dialect ros1|ros2|both</c>), each in a process of its own.</summary>
    public static async Task<ResultTable> ConcurrentGoalsOnlyAsync(Workload work, string dialect)
    {
        var table = new ResultTable();
        if (dialect is "ros2" or "both")
        {
            Progress("ROS 2 concurrent goals");
            AddConcurrent(table, "ROS 2", await GoalRowProcess.RunAsync("ros2", work.ConcurrentGoals), TimeSpan.FromSeconds(10));
        }

        if (dialect is "ros1" or "both")
        {
            Progress("ROS 1 concurrent goals");
            AddConcurrent(table, "ROS 1", await GoalRowProcess.RunAsync("ros1", work.Ros1Goals), Ros1ConcurrentLimit, Ros1ConcurrentPeakLimit);
        }

        return table;
    }

    /// <summary>Only the compression row and the relay limit it is measured against (<c>Benchmarks compression</c>).</summary>
    public static async Task<ResultTable> CompressionOnlyAsync(Workload work)
    {
        var table = new ResultTable();
        LoopResult relayLarge = (await PublishLoop.MediansAsync(new (string, Func<Task<LoopResult>>)[] { ("relay large", () => RelayThroughput.RunAsync(Workload.LargeBytes, work.LargeWarmup, work.LargeCount)) }))["relay large"];
        table.Add(LossRow("relay limit, 1 MB frames", MBps(relayLarge.PerSecond), relayLarge, 1, null));
        table.Add(await CompressionRowAsync(work, relayLarge.PerSecond));
        return table;
    }

    /// <summary>
    /// A throughput row with its targets: at 64 B ≥ 0.8× the relay limit and ≥ 1.5× roslibjs
    /// (and ROS#, where it was measured), at 1 MiB ≥ 0.5× and ≥ 2×; 0 lost in every row.
    /// </summary>
    private static ResultRow ThroughputRow(string name, string rate, LoopResult result, LoopResult relay, LoopResult? js, LoopResult? rs, bool small)
    {
        (double vsRelay, double vsPeers) = small ? (0.8, 1.5) : (0.5, 2.0);
        double toRelay = result.PerSecond / relay.PerSecond;
        double? toJs = js is null ? null : result.PerSecond / js.PerSecond;
        double? toRs = rs is null ? null : result.PerSecond / rs.PerSecond;
        bool met = toRelay >= vsRelay && (toJs is null || toJs >= vsPeers) && (toRs is null || toRs >= vsPeers)
            && result.Lost == 0 && relay.Lost == 0 && (js is null || js.Lost == 0) && (rs is null || rs.Lost == 0);
        string peers = rs is null ? "roslibjs" : "roslibjs and ROS#";
        return new ResultRow(name, Invariant($"{rate}; {result.Counts()}"), toRelay, toJs, Invariant($"≥ {vsRelay:0.0}× relay, ≥ {vsPeers:0.0}× {peers}, 0 lost"), met, toRs);
    }

    /// <summary>The targets against ROS# alone, measured in the same rounds: ≥ 1.5× at 64 B, ≥ 2× at 1 MiB, 0 lost on both sides.</summary>
    private static ResultRow VersusRosSharpRow(string name, (LoopResult Ours, LoopResult Rs) small, (LoopResult Ours, LoopResult Rs) large)
    {
        double toSmall = small.Ours.PerSecond / small.Rs.PerSecond, toLarge = large.Ours.PerSecond / large.Rs.PerSecond;
        long lost = small.Ours.Lost + small.Rs.Lost + large.Ours.Lost + large.Rs.Lost;
        return new ResultRow(
            name,
            Invariant($"{toSmall:0.00}× / {toLarge:0.00}×; lost {lost}"),
            Target: "≥ 1.5× / ≥ 2.0×, 0 lost",
            Met: toSmall >= 1.5 && toLarge >= 2.0 && lost == 0);
    }

    /// <summary>
    /// ROS#'s row of <paramref name="topic"/>, a baseline (ratio 1 in its own column), with what its
    /// runs said of themselves: how soon its loop of <c>Publish</c> calls returned against how long
    /// the <paramref name="count"/> measured messages took to arrive, and its peak working set then;
    /// or, not measured, why not.
    /// </summary>
    private static void AddRosSharpRow(ResultTable table, RosSharpPeer? peer, string? whyNot, BenchTopic topic, LoopResult? rs, LoopResult relay, LoopResult? js, int count)
    {
        bool small = topic == BenchTopic.Strings;
        string what = small ? "64 B std_msgs/String" : "1 MB sensor_msgs/Image";
        if (peer is null || rs is null)
        {
            table.Add(new ResultRow("ROS#, " + what, whyNot ?? "not measured"));
            return;
        }

        (double loop, long peak) = peer.Said(topic);
        string rate = small ? PerSecond(rs.PerSecond) : MBps(rs.PerSecond);
        table.Add(new ResultRow(
            $"{peer.Label}, {what}",
            Invariant($"{rate}; {rs.Counts()}; its loop of Publish calls, warm-up included, returned in {loop / 1000:0.00} s (median), the {count} measured messages took {count / rs.PerSecond:0.00} s to arrive; peak working set {peak / MB:0} MB"),
            rs.PerSecond / relay.PerSecond,
            js is null ? null : rs.PerSecond / js.PerSecond,
            VsRosSharp: 1));
    }

    /// <summary>A baseline or diagnostic row: its rate, its counts, no target.</summary>
    private static ResultRow LossRow(string name, string rate, LoopResult result, double? vsRelay, double? vsJs) =>
        new(name, Invariant($"{rate}; {result.Counts()}"), vsRelay, vsJs);

    private static void AddLatency(ResultTable table, string dialect, LatencyResult r, bool withTargets)
    {
        string checks = Checks(table, r.Goals, r.Lost, r.Wrong);
        table.Add(new ResultRow(
            $"{dialect} goal round trip, order 1, {r.Goals} sequential: p50 / p99",
            Invariant($"{r.P50Milliseconds:0.000} ms / {r.P99Milliseconds:0.000} ms; {checks}"),
            Target: withTargets ? "p50 ≤ 1 ms, p99 ≤ 5 ms" : "",
            Met: withTargets ? r.P50Milliseconds <= 1 && r.P99Milliseconds <= 5 && r.Lost + r.Wrong == 0 : null));
    }

    // The ROS 1 targets for the full workload's 1,000 goals: under 5 s, peak working set under 300 MB.
    private static readonly TimeSpan Ros1ConcurrentLimit = TimeSpan.FromSeconds(5);
    private const long Ros1ConcurrentPeakLimit = 300L * 1024 * 1024;

    private static void AddConcurrent(ResultTable table, string dialect, ConcurrentResult r, TimeSpan? limit, long? peakLimit = null)
    {
        string checks = Checks(table, r.Goals, r.Lost, r.Wrong);
        string target = limit is null ? "zero lost or wrong" : Invariant($"zero lost or wrong, < {limit.Value.TotalSeconds:0} s");
        table.Add(new ResultRow(
            $"{dialect} {r.Goals} concurrent goals, orders 1–{GoalRuns.MaxConcurrentOrder}, one server",
            Invariant($"{r.Wall.TotalSeconds:0.00} s, {r.GoalsPerSecond:0} goals/s, peak working set {r.PeakWorkingSet / MB:0} MB; {checks}"),
            Target: peakLimit is null ? target : Invariant($"{target}, peak < {peakLimit.Value / MB:0} MB"),
            Met: r.Lost + r.Wrong == 0 && (limit is null || r.Wall < limit) && (peakLimit is null || r.PeakWorkingSet < peakLimit)));
    }

    private static void ReportFailures(string dialect, FibonacciSession session)
    {
        foreach ((string how, int count) in session.Failures)
        {
            Console.Error.WriteLine($"{dialect}: {count} goals ended {how}");
        }
    }

    private static string Checks(ResultTable table, int goals, int lost, int wrong)
    {
        if (lost + wrong != 0)
        {
            table.CorrectnessPassed = false;
        }

        return Invariant($"lost {lost}, wrong {wrong} of {goals}");
    }

    private static string PerSecond(double rate) => Invariant($"{rate:0} msg/s");

    private static string MBps(double framesPerSecond) => Invariant($"{framesPerSecond * Workload.LargeBytes / MB:0.0} MB/s");

    private static string Invariant(FormattableString text) => text.ToString(CultureInfo.InvariantCulture);

    private static void Progress(string step) => Console.Error.WriteLine($"[{DateTime.Now:HH:mm:ss}] {step}");
}

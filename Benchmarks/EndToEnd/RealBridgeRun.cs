namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Net.WebSockets;
using System.Text;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using Ros1Image = RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using Ros1String = RosSharp.RosBridgeClient.MessageTypes.Std.String;

/// <summary>
/// <c>Benchmarks real-bridge --uri ws://…</c>: throughput through a real ROS 1 rosbridge_server
/// (never in CI: it needs a running ROS). Every loop is a plain loop of publish calls, counted by a
/// subscriber on its own connection, on a topic of its own; the rows are medians of interleaved
/// rounds, so the ratios within one run hold on a shared machine.
/// </summary>
/// <remarks>
/// Where the real bridge can lose messages, so that loss shows up as lost and is not hidden: every
/// subscribe says <c>throttle_rate</c> 0 and <c>queue_length</c> 0 (the bridge's defaults: no
/// throttling and no dropping queue between its ROS subscriber and the WebSocket; a slow
/// WebSocket then holds its ROS subscriber, and through TCP its ROS publisher), and every
/// advertise <c>queue_size</c> 100 (roslibjs's and the bridge's default): the rospy publisher's
/// queue, which drops its oldest messages when the subscriber side falls behind. The bridge's
/// incoming queue per connection is unbounded, so a publisher is never held back.
/// </remarks>
public static class RealBridgeRun
{
    /// <summary>The mode's name on the command line.</summary>
    public const string Mode = "real-bridge";

    private const double MB = 1024 * 1024;
    private const int QueueSize = 100;
    private const int SmallBytes = Workload.SmallBytes;
    private const uint Width = 1024;
    private const uint Height = Workload.LargeBytes / Width;

    // Every publish the real bridge sends carries this in its first bytes: "op": "publish" in its
    // JSON (with or without the space), the CBOR text string in its cbor frames. Its status
    // messages do not, so an error is not counted as a message.
    private const string PublishedMark = "publish";

    /// <summary>
    /// The rows against the bridge at <paramref name="uri"/>; with <paramref name="bridgePid"/> (the
    /// bridge's process on this machine), also the CPU the bridge spent per message in each loop.
    /// </summary>
    /// <param name="rospy">
    /// A Python with rospy (the ROS environment is this process's), or null. Given, a native ROS
    /// publisher (<see cref="RospyImagePublisher"/>) also publishes the images, so the bridge's cost
    /// of sending them is seen without that of receiving them from a WebSocket client.
    /// </param>
    /// <param name="only">
    /// The groups of loops to run (<c>socket</c>, <c>frames</c>, <c>rospy</c>, <c>ours</c>,
    /// <c>roslibjs</c>: the first word of their names), or null for all of them.
    /// </param>
    public static async Task<ResultTable> RunAsync(Uri uri, RealBridgeWorkload work, int? bridgePid, string? rospy = null, IReadOnlyCollection<string>? only = null)
    {
        string? roslibjsMissing = await RoslibjsThroughput.PrepareAsync();
        ISerializer[] serializers = work.BothSerializers ? new ISerializer[] { MicrosoftSerializer.Instance, NewtonsoftSerializer.Instance } : new ISerializer[] { MicrosoftSerializer.Instance };
        var runs = new List<(string, Func<Task<LoopResult>>)>();
        var samples = new Dictionary<string, List<Sample>>();
        void Add(string name, int warmup, Func<Task<LoopResult>> run)
        {
            if (only is not null && !only.Contains(name.Split(' ')[0]))
            {
                return;
            }

            var mine = samples[name] = new List<Sample>();
            runs.Add((name, async () =>
            {
                TimeSpan? before = bridgePid is int pid ? BridgeCpu.Read(pid) : null;
                LoopResult result = await run();
                TimeSpan? after = bridgePid is int again ? BridgeCpu.Read(again) : null;
                // Its warm-up included: the bridge handled every one of them.
                double? cpu = before is null || after is null ? null : (after.Value - before.Value).TotalMilliseconds / Math.Max(1, result.Arrived + warmup);
                mine.Add(new Sample(result, cpu));
                Console.Error.WriteLine(Invariant($"  {name}: {result.PerSecond:0.0} msg/s, {Counts(result)}") + (cpu is null ? "" : Invariant($", bridge CPU {cpu:0.00} ms/msg")));
                return result;
            }));
        }

        // Each JSON loop beside its cbor loop, so a burst of load falls on both alike.
        foreach (ISerializer serializer in serializers)
        {
            foreach (string compression in new[] { "none", "cbor" })
            {
                Add($"socket {serializer.Name} {compression}", work.LargeWarmup, () => OursToSocketAsync(uri, serializer, compression, work));
            }
        }

        foreach (string compression in new[] { "none", "cbor" })
        {
            Add($"frames {compression}", work.LargeWarmup, () => FramesToCounterAsync(uri, compression, work));
        }

        foreach (string compression in rospy is null ? Array.Empty<string>() : new[] { "none", "cbor" })
        {
            Add($"rospy {compression}", work.LargeWarmup, () => RospyToCounterAsync(uri, rospy!, compression, work));
        }

        foreach (bool small in new[] { true, false })
        {
            string size = small ? "small" : "large";
            int warmup = small ? work.SmallWarmup : work.LargeWarmup;
            Add("ours " + size, warmup, () => OursToCounterAsync(uri, small, work));
            if (roslibjsMissing is null)
            {
                Add("roslibjs " + size, warmup, () => RoslibjsToCounterAsync(uri, small, work));
            }
        }

        Dictionary<string, LoopResult> medians = await PublishLoop.MediansAsync(runs, work.Rounds);
        var table = new ResultTable();
        void AddCbor(string name, string loops)
        {
            if (medians.ContainsKey(loops + " cbor"))
            {
                table.Add(CborRow(name, medians[loops + " cbor"], medians[loops + " none"], samples[loops + " cbor"], samples[loops + " none"]));
            }
        }

        foreach (ISerializer serializer in serializers)
        {
            AddCbor(
                $"real bridge: ours (microsoft), 1 MB sensor_msgs/Image, plain Publish loop to a RosSocket subscriber ({serializer.Name}) decoding cbor vs JSON (medians of {work.Rounds})",
                $"socket {serializer.Name}");
        }

        AddCbor(
            $"real bridge: diagnostic, ready-made 1 MB sensor_msgs/Image JSON text frames (no client serializing) to a counting subscriber (no decoding), cbor vs JSON (medians of {work.Rounds})",
            "frames");
        AddCbor(
            $"real bridge: diagnostic, a native rospy publisher of 1 MB sensor_msgs/Image (queue_size 100, no WebSocket publisher) to a counting subscriber (no decoding), cbor vs JSON (medians of {work.Rounds})",
            "rospy");

        foreach (bool small in new[] { true, false })
        {
            string size = small ? "small" : "large";
            string what = small ? "64 B std_msgs/String" : "1 MB sensor_msgs/Image";
            LoopResult? ours = medians.GetValueOrDefault("ours " + size);
            LoopResult? js = medians.GetValueOrDefault("roslibjs " + size);
            if (ours is not null)
            {
                table.Add(new ResultRow(
                    $"real bridge: ours (microsoft), {what}, plain Publish loop to a counting subscriber (JSON), medians of {work.Rounds}",
                    Rate(ours, small) + Cpu(samples["ours " + size]),
                    VsRoslibjs: js is null ? null : ours.PerSecond / js.PerSecond));
            }

            if (js is not null)
            {
                table.Add(new ResultRow($"real bridge: roslibjs 2.1.0, {what}, plain publish loop to a counting subscriber (JSON), medians of {work.Rounds}", Rate(js, small) + Cpu(samples["roslibjs " + size]), VsRoslibjs: 1));
            }
            else if (roslibjsMissing is not null && (only is null || only.Contains("roslibjs")))
            {
                table.Add(new ResultRow($"real bridge: roslibjs 2.1.0, {what}", roslibjsMissing));
            }
        }

        return table;
    }

    /// <summary>The markdown of <paramref name="table"/> with the bridge and the load averages before and after (the machine is shared).</summary>
    public static string ToMarkdown(ResultTable table, string command, TimeSpan took, Uri uri, string loadBefore, string loadAfter)
    {
        string markdown = table.ToMarkdown(command, took);
        int at = markdown.IndexOf("\n\n", StringComparison.Ordinal);
        string lines = $"  \nBridge: {uri} (a real ROS 1 rosbridge_server)  \nLoad average (1/5/15 min): {loadBefore} before, {loadAfter} after";
        return markdown.Insert(at, lines);
    }

    /// <summary>The 1, 5 and 15 minute load averages, or <c>unknown</c>.</summary>
    public static string LoadAverage() =>
        System.IO.File.Exists("/proc/loadavg") ? string.Join(" ", System.IO.File.ReadAllText("/proc/loadavg").Split(' ').Take(3)) : "unknown";

    /// <summary>Our publisher's plain loop of 1 MiB images to a <see cref="RosSocket"/> subscriber that decodes every message, asking for <paramref name="compression"/>.</summary>
    private static async Task<LoopResult> OursToSocketAsync(Uri uri, ISerializer serializer, string compression, RealBridgeWorkload work)
    {
        BenchTopic topic = Images();
        await using RosSocket subscriber = await RosSocketThroughput.ConnectAsync(uri, serializer);
        var probed = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        ArrivalCounter? counter = null;
        subscriber.Subscribe<Ros1Image>(
            topic.Name,
            image =>
            {
                if (image.encoding == CountingSubscriber.ProbeMark)
                {
                    probed.TrySetResult();
                }
                else
                {
                    Volatile.Read(ref counter)?.Arrive();
                }
            },
            throttle_rate: 0,
            queue_length: 0,
            compression: compression);
        return await PublishAsync(uri, topic, probed.Task, next => Volatile.Write(ref counter, next), work.LargeWarmup, work.LargeCount, Image());
    }

    /// <summary>Our publisher's plain loop to a <see cref="CountingSubscriber"/> (JSON).</summary>
    private static async Task<LoopResult> OursToCounterAsync(Uri uri, bool small, RealBridgeWorkload work)
    {
        BenchTopic topic = small ? Strings() : Images();
        await using CountingSubscriber subscriber = await CountingSubscriber.ConnectAsync(uri, Subscribe(topic, "none"), PublishedMark);
        Message message = small ? new Ros1String { data = new string('x', SmallBytes) } : Image();
        (int warmup, int count) = small ? (work.SmallWarmup, work.SmallCount) : (work.LargeWarmup, work.LargeCount);
        return await PublishAsync(uri, topic, subscriber.Probed, subscriber.CountWith, warmup, count, message);
    }

    /// <summary>
    /// The bridge's own ceiling, whoever publishes: the same publish, serialized once, sent as a
    /// text frame in a plain loop from a raw WebSocket, to a <see cref="CountingSubscriber"/> asking
    /// for <paramref name="compression"/>.
    /// </summary>
    private static async Task<LoopResult> FramesToCounterAsync(Uri uri, string compression, RealBridgeWorkload work)
    {
        BenchTopic topic = Images();
        await using CountingSubscriber subscriber = await CountingSubscriber.ConnectAsync(uri, Subscribe(topic, compression), PublishedMark);
        using ClientWebSocket probe = await SubscriptionProbe.OpenUntilAsync(uri, subscriber.Probed, topic.Name, topic.Type, topic.Probe);
        using var sender = new ClientWebSocket();
        await sender.ConnectAsync(uri, CancellationToken.None);
        await SendTextAsync(sender, $"{{\"op\":\"advertise\",\"topic\":\"{topic.Name}\",\"type\":\"{topic.Type}\",\"queue_size\":{QueueSize}}}");
        byte[] frame = Encoding.UTF8.GetBytes(
            $"{{\"op\":\"publish\",\"topic\":\"{topic.Name}\",\"msg\":{{\"header\":{{\"seq\":0,\"stamp\":{{\"secs\":0,\"nsecs\":0}},\"frame_id\":\"\"}},"
            + $"\"height\":{Height},\"width\":{Width},\"encoding\":\"mono8\",\"is_bigendian\":0,\"step\":{Width},\"data\":\"{Convert.ToBase64String(Image().data)}\"}}}}");
        LoopResult result = await PublishLoop.RunAsync(subscriber.CountWith, work.LargeWarmup, work.LargeCount, async total =>
        {
            for (int i = 0; i < total; i++)
            {
                await sender.SendAsync(frame, WebSocketMessageType.Text, true, CancellationToken.None);
            }

            return total;
        });
        sender.Abort();
        probe.Abort();
        return result;
    }

    /// <summary>roslibjs's plain loop (ROS 1 types) to a <see cref="CountingSubscriber"/> (JSON); it advertises with <c>queue_size</c> 100 itself.</summary>
    private static async Task<LoopResult> RoslibjsToCounterAsync(Uri uri, bool small, RealBridgeWorkload work)
    {
        BenchTopic topic = small ? Strings() : Images();
        await using CountingSubscriber subscriber = await CountingSubscriber.ConnectAsync(uri, Subscribe(topic, "none"), PublishedMark);
        using ClientWebSocket probe = await SubscriptionProbe.OpenUntilAsync(uri, subscriber.Probed, topic.Name, topic.Type, topic.Probe);
        (int warmup, int count) = small ? (work.SmallWarmup, work.SmallCount) : (work.LargeWarmup, work.LargeCount);
        RoslibjsPublisher? node = null;
        try
        {
            return await PublishLoop.RunAsync(subscriber.CountWith, warmup, count, async total =>
            {
                (node, int sent) = await RoslibjsPublisher.PublishAsync(uri, topic.Name, small ? "string" : "image", small ? SmallBytes : Workload.LargeBytes, total, "ros1");
                return sent;
            });
        }
        finally
        {
            probe.Abort();
            if (node is not null)
            {
                await node.DisposeAsync();
            }
        }
    }

    /// <summary>
    /// A native ROS publisher's plain loop of 1 MiB images (<see cref="RospyImagePublisher"/>, run by
    /// <paramref name="python"/>) to a <see cref="CountingSubscriber"/> asking for <paramref name="compression"/>.
    /// </summary>
    private static async Task<LoopResult> RospyToCounterAsync(Uri uri, string python, string compression, RealBridgeWorkload work)
    {
        BenchTopic topic = Images();
        await using CountingSubscriber subscriber = await CountingSubscriber.ConnectAsync(uri, Subscribe(topic, compression), PublishedMark);
        await using RospyImagePublisher publisher = RospyImagePublisher.Start(python, topic.Name, Workload.LargeBytes);
        // Its probes reach the subscriber once the bridge's ROS subscription has connected to it.
        await subscriber.Probed.WaitAsync(TimeSpan.FromSeconds(30));
        return await PublishLoop.RunAsync(subscriber.CountWith, work.LargeWarmup, work.LargeCount, publisher.PublishAsync);
    }

    /// <summary>
    /// Probes <paramref name="topic"/> until the subscriber has a probe (the bridge's ROS
    /// subscription is connected to its ROS publisher), then runs our publisher's plain loop of
    /// <paramref name="message"/>; the probe's connection stays open until the loop is counted.
    /// </summary>
    private static async Task<LoopResult> PublishAsync(Uri uri, BenchTopic topic, Task probed, Action<ArrivalCounter> count, int warmup, int measured, Message message)
    {
        using ClientWebSocket probe = await SubscriptionProbe.OpenUntilAsync(uri, probed, topic.Name, topic.Type, topic.Probe);
        await using RosSocket publisher = await RosSocketThroughput.ConnectAsync(uri, MicrosoftSerializer.Instance);
        string id = publisher.Advertise(topic.Name, topic.Type, queueSize: QueueSize);
        LoopResult result = await PublishLoop.RunAsync(count, warmup, measured, RosSocketThroughput.PlainLoop(publisher, id, message));
        probe.Abort();
        return result with { DroppedByClient = publisher.DroppedPublishes };
    }

    /// <summary>
    /// The cbor row: the medians' ratio, each round's (its JSON and cbor loops ran one after the
    /// other), and the bridge's median CPU per message of each, which load does not skew.
    /// </summary>
    private static ResultRow CborRow(string name, LoopResult cbor, LoopResult json, List<Sample> cborRounds, List<Sample> jsonRounds)
    {
        string rounds = string.Join(", ", cborRounds.Zip(jsonRounds, (c, j) => Invariant($"{c.Result.PerSecond / j.Result.PerSecond:0.00}×")));
        double? cborCpu = MedianCpu(cborRounds), jsonCpu = MedianCpu(jsonRounds);
        string cpu = cborCpu is null || jsonCpu is null
            ? ""
            : Invariant($"; bridge CPU per message {cborCpu:0} ms vs {jsonCpu:0} ms ({jsonCpu / cborCpu:0.00}× less with cbor)");
        return new ResultRow(
            name,
            Invariant($"{MBps(cbor)} vs {MBps(json)}: {cbor.PerSecond / json.PerSecond:0.00}× (rounds {rounds}){cpu}; cbor {Counts(cbor)}; JSON {Counts(json)}"),
            Target: "as through our bridge: cbor ≥ 3× JSON",
            Met: cbor.PerSecond / json.PerSecond >= 3);
    }

    private static string Cpu(List<Sample> rounds) => MedianCpu(rounds) is double cpu ? Invariant($"; bridge CPU {cpu:0.00} ms/msg") : "";

    private static double? MedianCpu(List<Sample> rounds)
    {
        double[] known = rounds.Where(r => r.CpuMilliseconds is not null).Select(r => r.CpuMilliseconds!.Value).OrderBy(c => c).ToArray();
        return known.Length == 0 ? null : known[known.Length / 2];
    }

    private static string Rate(LoopResult result, bool small) =>
        Invariant($"{(small ? Invariant($"{result.PerSecond:0} msg/s") : MBps(result))}; {Counts(result)}");

    // The real bridge reports no drops: what did not arrive is lost, and only our client's own drops are known.
    private static string Counts(LoopResult r) =>
        Invariant($"sent {r.Sent}, arrived {r.Arrived}, lost {r.Lost}") + (r.DroppedByClient == 0 ? "" : Invariant($" (dropped by our client {r.DroppedByClient})"));

    private static string MBps(LoopResult result) => Invariant($"{result.PerSecond * Width * Height / MB:0.0} MB/s");

    private static string Subscribe(BenchTopic topic, string compression) =>
        $"{{\"op\":\"subscribe\",\"id\":\"bench\",\"topic\":\"{topic.Name}\",\"type\":\"{topic.Type}\",\"compression\":\"{compression}\",\"throttle_rate\":0,\"queue_length\":0}}";

    private static BenchTopic Strings() => new(Unique("/rossharp_bench_string"), "std_msgs/String", $"{{\"data\":\"{CountingSubscriber.ProbeMark}\"}}");

    // Fields left out take their defaults on the real bridge.
    private static BenchTopic Images() => new(Unique("/rossharp_bench_image"), "sensor_msgs/Image", $"{{\"encoding\":\"{CountingSubscriber.ProbeMark}\"}}");

    private static string Unique(string prefix) => $"{prefix}_{Guid.NewGuid():N}";

    private static Ros1Image Image()
    {
        var data = new byte[Width * Height];
        for (int i = 0; i < data.Length; i++)
        {
            data[i] = (byte)(i * 31);
        }

        return new Ros1Image { height = Height, width = Width, encoding = "mono8", step = Width, data = data };
    }

    private static Task SendTextAsync(ClientWebSocket socket, string text) =>
        socket.SendAsync(Encoding.UTF8.GetBytes(text), WebSocketMessageType.Text, true, CancellationToken.None);

    private static string Invariant(FormattableString text) => text.ToString(CultureInfo.InvariantCulture);

    /// <summary>One loop's outcome and the bridge's CPU per message in it, when known.</summary>
    private sealed record Sample(LoopResult Result, double? CpuMilliseconds);
}

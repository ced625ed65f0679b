namespace RosSharp.Benchmarks.Micro;

extern alias ros2;

using System;
using System.Buffers;
using System.Collections.Generic;
using System.Diagnostics;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;
using Ros2Image = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using Ros2LaserScan = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.LaserScan;
using Ros2String = ros2::RosSharp.RosBridgeClient.MessageTypes.Std.String;

/// <summary>
/// What one publish costs each serializer in process, on the path a <c>RosSocket</c> takes: the
/// publish operation serialized into a pooled UTF-8 frame (the e2e rows' publisher), and a received
/// frame parsed and its <c>msg</c> converted to its type (a subscriber), for a 1 MiB image (base64
/// dominates), a 64 B text (per-message overhead) and a laser scan (two float arrays). Stopwatch loops, the two
/// serializers alternating in rounds in one run, so the Newtonsoft ÷ System.Text.Json ratio holds
/// on a shared machine; allocations are exact (bytes allocated on the measuring thread).
/// </summary>
public static class PublishFrameCost
{
    /// <summary>The mode's name on the command line.</summary>
    public const string Mode = "publish-frame";

    private delegate void Operation();

    /// <summary>Prints a markdown table: per message ms and bytes allocated, both serializers, and their ratio.</summary>
    public static int Run(bool quick)
    {
        int rounds = quick ? 3 : 7;
        Publication image = SamplePayloads.ImagePublication(1024 * 1024);
        Publication scan = SamplePayloads.LaserScanPublication(1_080);
        var text = new Publication { id = "publish:/bench_string:1", topic = "/bench_string", msg = new Ros2String { data = new string('x', 64) } };
        byte[] imageMicrosoft = MicrosoftSerializer.Instance.Serialize(image);
        byte[] imageNewtonsoft = NewtonsoftSerializer.Instance.Serialize(image);
        byte[] scanMicrosoft = MicrosoftSerializer.Instance.Serialize(scan);
        byte[] scanNewtonsoft = NewtonsoftSerializer.Instance.Serialize(scan);

        var rows = new List<(string Name, int Count, Operation Microsoft, Operation Newtonsoft)>
        {
            ("publish frame, 1 MiB sensor_msgs/Image", quick ? 100 : 400, () => Pooled(MicrosoftSerializer.SerializePooled(image)), () => Pooled(NewtonsoftSerializer.SerializePooled(image))),
            ("publish frame, 64 B std_msgs/String", quick ? 50_000 : 200_000, () => Pooled(MicrosoftSerializer.SerializePooled(text)), () => Pooled(NewtonsoftSerializer.SerializePooled(text))),
            ("publish frame, sensor_msgs/LaserScan of 1,080 beams", quick ? 500 : 2_000, () => Pooled(MicrosoftSerializer.SerializePooled(scan)), () => Pooled(NewtonsoftSerializer.SerializePooled(scan))),
            ("receive, 1 MiB sensor_msgs/Image (parse + msg to type)", quick ? 50 : 200, () => Receive<Ros2Image>(MicrosoftSerializer.Instance, imageMicrosoft), () => Receive<Ros2Image>(NewtonsoftSerializer.Instance, imageNewtonsoft)),
            ("receive, sensor_msgs/LaserScan of 1,080 beams", quick ? 500 : 2_000, () => Receive<Ros2LaserScan>(MicrosoftSerializer.Instance, scanMicrosoft), () => Receive<Ros2LaserScan>(NewtonsoftSerializer.Instance, scanNewtonsoft)),
        };

        Console.WriteLine("| operation | microsoft ms/msg | microsoft B/msg | newtonsoft ms/msg | newtonsoft B/msg | newtonsoft ÷ microsoft (time) |");
        Console.WriteLine("|---|---|---|---|---|---|");
        foreach ((string name, int count, Operation microsoft, Operation newtonsoft) in rows)
        {
            // Warm-up: JIT, contracts, the pool's buckets.
            Measure(microsoft, Math.Max(count / 10, 2));
            Measure(newtonsoft, Math.Max(count / 10, 2));
            var microsoftTimes = new List<double>();
            var newtonsoftTimes = new List<double>();
            long microsoftBytes = 0, newtonsoftBytes = 0;
            for (int round = 0; round < rounds; round++)
            {
                (double ms, long bytes) = Measure(microsoft, count);
                microsoftTimes.Add(ms);
                microsoftBytes = bytes;
                (ms, bytes) = Measure(newtonsoft, count);
                newtonsoftTimes.Add(ms);
                newtonsoftBytes = bytes;
            }

            double m = Median(microsoftTimes), n = Median(newtonsoftTimes);
            Console.WriteLine($"| {name} | {m:0.0000} | {microsoftBytes:N0} | {n:0.0000} | {newtonsoftBytes:N0} | {n / m:0.00}× |");
        }

        (byte[] Buffer, int Length) m1 = MicrosoftSerializer.SerializePooled(image), n1 = NewtonsoftSerializer.SerializePooled(image);
        Console.WriteLine($"// pooled image frames: {m1.Length:N0} B in a rented {m1.Buffer.Length:N0} (microsoft), {n1.Length:N0} B in a rented {n1.Buffer.Length:N0} (newtonsoft), same bytes: {m1.Buffer.AsSpan(0, m1.Length).SequenceEqual(n1.Buffer.AsSpan(0, n1.Length))}");
        Pooled(m1);
        Pooled(n1);
        Console.WriteLine($"// medians of {rounds} alternating rounds; wire bytes of the image frame: {imageMicrosoft.Length:N0} (microsoft) / {imageNewtonsoft.Length:N0} (newtonsoft)");
        return 0;
    }

    private static void Pooled((byte[] Buffer, int Length) frame) => ArrayPool<byte>.Shared.Return(frame.Buffer);

    private static void Receive<T>(ISerializer serializer, byte[] frame) =>
        GC.KeepAlive(serializer.Parse(frame).GetPayload("msg")!.Deserialize<T>());

    private static (double MsPerMessage, long BytesPerMessage) Measure(Operation operation, int count)
    {
        long before = GC.GetAllocatedBytesForCurrentThread();
        var clock = Stopwatch.StartNew();
        for (int i = 0; i < count; i++)
        {
            operation();
        }

        clock.Stop();
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        return (clock.Elapsed.TotalMilliseconds / count, allocated / count);
    }

    private static double Median(List<double> values)
    {
        values.Sort();
        return values[values.Count / 2];
    }
}

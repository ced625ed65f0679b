namespace RosSharp.Benchmarks.EndToEnd;

/// <summary>A throughput row's topic: its ROS type and a probe message of that type (see <see cref="SubscriptionProbe"/>).</summary>
public sealed record BenchTopic(string Name, string Type, string Probe)
{
    /// <summary>std_msgs/String, the 64 B rows.</summary>
    public static BenchTopic Strings { get; } = new("/bench_string", "std_msgs/msg/String", $"{{\"data\":\"{CountingSubscriber.ProbeMark}\"}}");

    /// <summary>sensor_msgs/Image, the 1 MiB rows; the probe has no pixels.</summary>
    public static BenchTopic Images { get; } = new(
        "/bench_image",
        "sensor_msgs/msg/Image",
        $"{{\"header\":{{\"stamp\":{{\"sec\":0,\"nanosec\":0}},\"frame_id\":\"\"}},\"height\":0,\"width\":0,\"encoding\":\"{CountingSubscriber.ProbeMark}\",\"is_bigendian\":0,\"step\":0,\"data\":\"\"}}");
}

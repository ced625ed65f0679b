namespace RosSharp.Benchmarks.Micro;

extern alias ros2;

using System;
using BenchmarkDotNet.Attributes;
using BenchmarkDotNet.Configs;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;
using Ros2LaserScan = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.LaserScan;
using Ros2PointCloud2 = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.PointCloud2;

/// <summary>
/// Large generated ROS 2 sensor messages through both serializers: a 640 × 480 point cloud
/// (4.9 MB of bytes, base64 on the wire) and a 1,080-beam laser scan (two float32 arrays, where
/// number formatting dominates). Each category is one operation on one message, and System.Text.Json
/// is its baseline, so the ratio column reads "Newtonsoft takes n× as long" within one run.
/// </summary>
[MemoryDiagnoser]
[CategoriesColumn]
[GroupBenchmarksBy(BenchmarkLogicalGroupRule.ByCategory)]
public class LargeMessageBenchmarks
{
    private const string CloudSerialize = "PointCloud2 640x480 serialize";
    private const string CloudDeserialize = "PointCloud2 640x480 deserialize";
    private const string ScanSerialize = "LaserScan 1080 serialize";
    private const string ScanDeserialize = "LaserScan 1080 deserialize";

    private readonly Publication cloud = SamplePayloads.PointCloudPublication(640, 480);
    private readonly Publication scan = SamplePayloads.LaserScanPublication(1_080);
    private byte[] cloudJsonMicrosoft = null!;
    private byte[] cloudJsonNewtonsoft = null!;
    private byte[] scanJsonMicrosoft = null!;
    private byte[] scanJsonNewtonsoft = null!;

    /// <summary>Serializes each message once with each serializer, so each deserialize reads its own serializer's bytes.</summary>
    [GlobalSetup]
    public void Setup()
    {
        cloudJsonMicrosoft = MicrosoftSerializer.Instance.Serialize(cloud);
        cloudJsonNewtonsoft = NewtonsoftSerializer.Instance.Serialize(cloud);
        scanJsonMicrosoft = MicrosoftSerializer.Instance.Serialize(scan);
        scanJsonNewtonsoft = NewtonsoftSerializer.Instance.Serialize(scan);
        // The sizes on the wire belong with the times: the results file quotes them.
        Console.WriteLine($"// wire bytes: PointCloud2 {cloudJsonMicrosoft.Length:N0} (microsoft) / {cloudJsonNewtonsoft.Length:N0} (newtonsoft), LaserScan {scanJsonMicrosoft.Length:N0} / {scanJsonNewtonsoft.Length:N0}");
    }

    [Benchmark(Baseline = true)]
    [BenchmarkCategory(CloudSerialize)]
    public byte[] PointCloud2_serialize_microsoft() => MicrosoftSerializer.Instance.Serialize(cloud);

    [Benchmark]
    [BenchmarkCategory(CloudSerialize)]
    public byte[] PointCloud2_serialize_newtonsoft() => NewtonsoftSerializer.Instance.Serialize(cloud);

    [Benchmark(Baseline = true)]
    [BenchmarkCategory(CloudDeserialize)]
    public Ros2PointCloud2 PointCloud2_deserialize_microsoft() => MicrosoftSerializer.Instance.Parse(cloudJsonMicrosoft).GetPayload("msg")!.Deserialize<Ros2PointCloud2>();

    [Benchmark]
    [BenchmarkCategory(CloudDeserialize)]
    public Ros2PointCloud2 PointCloud2_deserialize_newtonsoft() => NewtonsoftSerializer.Instance.Parse(cloudJsonNewtonsoft).GetPayload("msg")!.Deserialize<Ros2PointCloud2>();

    [Benchmark(Baseline = true)]
    [BenchmarkCategory(ScanSerialize)]
    public byte[] LaserScan_serialize_microsoft() => MicrosoftSerializer.Instance.Serialize(scan);

    [Benchmark]
    [BenchmarkCategory(ScanSerialize)]
    public byte[] LaserScan_serialize_newtonsoft() => NewtonsoftSerializer.Instance.Serialize(scan);

    [Benchmark(Baseline = true)]
    [BenchmarkCategory(ScanDeserialize)]
    public Ros2LaserScan LaserScan_deserialize_microsoft() => MicrosoftSerializer.Instance.Parse(scanJsonMicrosoft).GetPayload("msg")!.Deserialize<Ros2LaserScan>();

    [Benchmark]
    [BenchmarkCategory(ScanDeserialize)]
    public Ros2LaserScan LaserScan_deserialize_newtonsoft() => NewtonsoftSerializer.Instance.Parse(scanJsonNewtonsoft).GetPayload("msg")!.Deserialize<Ros2LaserScan>();
}

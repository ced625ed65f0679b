namespace RosSharp.Benchmarks.Micro;

extern alias ros2;

using BenchmarkDotNet.Attributes;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;
using Ros2Image = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;

/// <summary>
/// Serialize and deserialize, with each serializer, the envelopes that dominate real traffic.
/// Deserialize does what the receive path does: one parse of the envelope, then the payload to its type.
/// </summary>
[MemoryDiagnoser]
public class SerializerBenchmarks
{
    private readonly Publication feedback = SamplePayloads.FibonacciFeedback(1_000);
    private readonly Publication image = SamplePayloads.ImagePublication(1024 * 1024);
    private readonly ActionGoalRequest goal = SamplePayloads.SendActionGoal();
    private byte[] feedbackJson = null!;
    private byte[] imageJson = null!;
    private byte[] goalJson = null!;
    private ISerializer serializer = null!;

    /// <summary>The serializer under test.</summary>
    [Params("microsoft", "newtonsoft")]
    public string Serializer { get; set; } = "microsoft";

    /// <summary>Serializes each envelope once, so the deserialize benchmarks read the serializer's own bytes.</summary>
    [GlobalSetup]
    public void Setup()
    {
        serializer = Serializer == "newtonsoft" ? NewtonsoftSerializer.Instance : MicrosoftSerializer.Instance;
        feedbackJson = serializer.Serialize(feedback);
        imageJson = serializer.Serialize(image);
        goalJson = serializer.Serialize(goal);
    }

    [Benchmark]
    public byte[] Serialize_feedback_1000() => serializer.Serialize(feedback);

    [Benchmark]
    public FibonacciFeedback Deserialize_feedback_1000() => serializer.Parse(feedbackJson).GetPayload("msg")!.Deserialize<FibonacciFeedback>();

    [Benchmark]
    public byte[] Serialize_image_1MB() => serializer.Serialize(image);

    [Benchmark]
    public Ros2Image Deserialize_image_1MB() => serializer.Parse(imageJson).GetPayload("msg")!.Deserialize<Ros2Image>();

    [Benchmark]
    public byte[] Serialize_send_action_goal() => serializer.Serialize(goal);

    [Benchmark]
    public FibonacciGoal Deserialize_send_action_goal() => serializer.Parse(goalJson).GetPayload("args")!.Deserialize<FibonacciGoal>();
}

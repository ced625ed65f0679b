namespace RosSharp.Benchmarks.EndToEnd;

/// <summary>How many messages each loop of <see cref="RealBridgeRun"/> publishes (warm-up, then measured), and how many interleaved rounds it takes the medians of.</summary>
/// <param name="BothSerializers">
/// Whether the cbor-vs-JSON subscriber is measured with Newtonsoft too, not only System.Text.Json:
/// two more 1 MiB loops a round on a bridge that takes seconds for each (its decoding is a few
/// milliseconds of a message that costs the real bridge about 100).
/// </param>
public sealed record RealBridgeWorkload(int SmallWarmup, int SmallCount, int LargeWarmup, int LargeCount, int Rounds, bool BothSerializers = false)
{
    /// <summary>Moderate, as the real bridge is shared: a loop is seconds of its time, not minutes.</summary>
    public static RealBridgeWorkload Default { get; } = new(500, 10_000, 5, 50, 3);

    /// <summary>A try-out: a tenth of the messages, one round.</summary>
    public static RealBridgeWorkload Quick { get; } = new(50, 1_000, 2, 5, 1);
}

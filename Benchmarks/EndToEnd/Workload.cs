namespace RosSharp.Benchmarks.EndToEnd;

using System;

/// <summary>How many messages each throughput row's loop publishes (warm-up, then measured), and how many goals each goal row sends.</summary>
public sealed record Workload(int SmallWarmup, int SmallCount, int LargeWarmup, int LargeCount, int SequentialGoals, int ConcurrentGoals, int Ros1Goals)
{
    public const int SmallBytes = 64;
    public const int LargeBytes = 1024 * 1024;

    public static Workload Full { get; } = new(5_000, 100_000, 10, 200, 2_000, 10_000, 1_000);

    public static Workload Quick { get; } = new(500, 5_000, 2, 10, 200, 1_000, 200);

    public static TimeSpan Timeout { get; } = TimeSpan.FromSeconds(60);
}

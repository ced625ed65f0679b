namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Globalization;
using System.Linq;

/// <summary>
/// One publish loop's outcome, counted after its warm-up: how many were sent, how many the
/// subscriber got, how many never came, and the rate at which they came.
/// </summary>
/// <param name="DroppedByBridge">What the bridge dropped for the subscriber, its send queue being full (where the row goes through our bridge).</param>
/// <param name="DroppedByClient">What our publishing socket dropped, its outgoing queue full past its wait (where the publisher is ours).</param>
public sealed record LoopResult(long Sent, long Arrived, long Lost, double PerSecond, long DroppedByBridge = 0, long DroppedByClient = 0)
{
    /// <summary>The median rate of <paramref name="rounds"/>, and their messages summed.</summary>
    public static LoopResult Median(LoopResult[] rounds)
    {
        double[] rates = rounds.Select(r => r.PerSecond).OrderBy(r => r).ToArray();
        return new LoopResult(
            rounds.Sum(r => r.Sent), rounds.Sum(r => r.Arrived), rounds.Sum(r => r.Lost), rates[rates.Length / 2], rounds.Sum(r => r.DroppedByBridge), rounds.Sum(r => r.DroppedByClient));
    }

    /// <summary>The counts as the table shows them, with where the lost ones went when that is known.</summary>
    public string Counts() => Lost == 0
        ? string.Create(CultureInfo.InvariantCulture, $"sent {Sent}, arrived {Arrived}, lost {Lost}")
        : string.Create(CultureInfo.InvariantCulture, $"sent {Sent}, arrived {Arrived}, lost {Lost} (dropped by the bridge {DroppedByBridge}, by the client {DroppedByClient})");
}

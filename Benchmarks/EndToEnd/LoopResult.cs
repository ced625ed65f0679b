namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Globalization;
using System.Linq;

/// <summary>
/// One publish loop's outcome, counted after its warm-up: how many were sent, how many the
/// subscriber got, how many never came, and the rate at which they came.
/// </summary>
public sealed record LoopResult(long Sent, long Arrived, long Lost, double PerSecond)
{
    /// <summary>The median rate of <paramref name="rounds"/>, and their messages summed.</summary>
    public static LoopResult Median(LoopResult[] rounds)
    {
        double[] rates = rounds.Select(r => r.PerSecond).OrderBy(r => r).ToArray();
        return new LoopResult(rounds.Sum(r => r.Sent), rounds.Sum(r => r.Arrived), rounds.Sum(r => r.Lost), rates[rates.Length / 2]);
    }

    /// <summary>The counts as the table shows them.</summary>
    public string Counts() => string.Create(CultureInfo.InvariantCulture, $"sent {Sent}, arrived {Arrived}, lost {Lost}");
}

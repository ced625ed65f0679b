namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Diagnostics;
using System.Threading;

/// <summary>Samples this process's working set every 20 ms until stopped and keeps the largest.</summary>
public sealed class PeakWorkingSet : IDisposable
{
    private readonly Timer timer;
    private long peak;

    public PeakWorkingSet()
    {
        peak = Environment.WorkingSet;
        timer = new Timer(_ => Sample(), null, TimeSpan.Zero, TimeSpan.FromMilliseconds(20));
    }

    /// <summary>Stops sampling and returns the peak in bytes (including a last sample now).</summary>
    public long Stop()
    {
        timer.Change(Timeout.Infinite, Timeout.Infinite);
        Sample();
        return Interlocked.Read(ref peak);
    }

    public void Dispose() => timer.Dispose();

    private void Sample()
    {
        using Process self = Process.GetCurrentProcess();
        long now = self.WorkingSet64;
        long seen;
        while (now > (seen = Interlocked.Read(ref peak)) && Interlocked.CompareExchange(ref peak, now, seen) != seen)
        {
        }
    }
}

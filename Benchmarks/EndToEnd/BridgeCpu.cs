namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Globalization;
using System.IO;

/// <summary>
/// The CPU time a process has used, all its threads (Linux <c>/proc/PID/stat</c>, user and
/// system). On a shared machine a process's wall-clock rate measures the scheduler as much as the
/// process; the CPU it spends on each message does not, so the real bridge's per-message cost is
/// read this way beside its rate.
/// </summary>
public static class BridgeCpu
{
    // USER_HZ: the unit of utime and stime, 100 on every Linux that .NET runs on.
    private const double TicksPerSecond = 100;

    /// <summary>What process <paramref name="pid"/> has used so far, or null when it cannot be read (no such process, not Linux).</summary>
    public static TimeSpan? Read(int pid)
    {
        string text;
        try
        {
            text = File.ReadAllText($"/proc/{pid}/stat");
        }
        catch (IOException)
        {
            return null;
        }
        catch (UnauthorizedAccessException)
        {
            return null;
        }

        // The command name, in parentheses, may hold spaces: the fields are counted after it (utime is field 14, stime 15).
        string[] fields = text[(text.LastIndexOf(')') + 2)..].Split(' ');
        return TimeSpan.FromSeconds((long.Parse(fields[11], CultureInfo.InvariantCulture) + long.Parse(fields[12], CultureInfo.InvariantCulture)) / TicksPerSecond);
    }
}

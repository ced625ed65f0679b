namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>ROS 1 time stamps (<c>{secs, nsecs}</c>) as actionlib compares them.</summary>
internal static class RosTime
{
    private const long NanosecondsPerTick = 100;

    public static Time Now() => From(DateTime.UtcNow);

    public static Time From(DateTime utc)
    {
        long ticks = Math.Max(0, (utc.ToUniversalTime() - DateTime.UnixEpoch).Ticks);
        return new Time
        {
            secs = (uint)(ticks / TimeSpan.TicksPerSecond),
            nsecs = (uint)(ticks % TimeSpan.TicksPerSecond * NanosecondsPerTick),
        };
    }

    public static Time Zero() => new();

    public static bool IsZero(Time? stamp) => stamp is null || (stamp.secs == 0 && stamp.nsecs == 0);

    public static int Compare(Time a, Time b) =>
        a.secs != b.secs ? a.secs.CompareTo(b.secs) : a.nsecs.CompareTo(b.nsecs);

    public static Time Copy(Time? stamp) => stamp is null ? new Time() : new Time { secs = stamp.secs, nsecs = stamp.nsecs };
}

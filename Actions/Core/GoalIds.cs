namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Threading;

/// <summary>
/// Goal ids that are unique across clients and processes: a random prefix (a whole GUID), a counter
/// and the time. The real ROS 2 bridge keeps one goal table for every connection, and actionlib
/// servers key goals by id alone, so an id must not repeat anywhere another process might use it.
/// </summary>
internal sealed class GoalIds
{
    private readonly string prefix = "rossharp_" + Guid.NewGuid().ToString("N");
    private long next;

    // Invariant, so the seconds read the same (with a point) whatever the process's culture.
    public string Next(DateTime now) =>
        FormattableString.Invariant($"{prefix}-{Interlocked.Increment(ref next)}-{(now - DateTime.UnixEpoch).TotalSeconds:0.000000}");
}

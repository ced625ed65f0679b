namespace RosSharp.RosBridgeClient.Actions.Internal;

using System;
using System.Threading;

/// <summary>Goal ids that are unique across clients and processes: a random client prefix, a counter and the time.</summary>
internal sealed class GoalIds
{
    private readonly string prefix = "rossharp_" + Guid.NewGuid().ToString("N").Substring(0, 12);
    private long next;

    public string Next(DateTime now) =>
        $"{prefix}-{Interlocked.Increment(ref next)}-{(now - DateTime.UnixEpoch).TotalSeconds:0.000000}";
}

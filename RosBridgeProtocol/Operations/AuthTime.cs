namespace RosSharp.RosBridgeClient.Operations;

/// <summary>A time in the <c>auth</c> operation: seconds and nanoseconds since the Unix epoch.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class AuthTime
{
    /// <summary>Whole seconds.</summary>
    public long secs { get; set; }

    /// <summary>Nanoseconds past <see cref="secs"/>.</summary>
    public long nsecs { get; set; }
}
#pragma warning restore CA1707, IDE1006

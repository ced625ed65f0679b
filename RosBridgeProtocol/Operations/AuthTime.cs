namespace RosSharp.RosBridgeClient.Operations;

using System;

/// <summary>
/// A time in the <c>auth</c> operation, since the Unix epoch. On the wire it is a number of whole
/// seconds, as rosbridge reads <c>t</c> and <c>end</c> and as rosauth's MAC covers them, so
/// <see cref="nsecs"/> is not sent. Read back, a number (whole or fractional seconds) and the
/// object forms <c>{secs, nsecs}</c> and <c>{sec, nanosec}</c> are all taken.
/// </summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class AuthTime
{
    /// <summary>Whole seconds.</summary>
    public long secs { get; set; }

    /// <summary>Nanoseconds past <see cref="secs"/>; kept here, not sent.</summary>
    public long nsecs { get; set; }

    /// <summary>The time of a number of seconds that may have a fraction, as a float <c>t</c> means it.</summary>
    internal static AuthTime FromSeconds(double seconds)
    {
        if (double.IsNaN(seconds) || double.IsInfinity(seconds) || Math.Abs(seconds) > long.MaxValue / 2.0)
        {
            throw new FormatException($"{seconds} is not a time in seconds.");
        }

        double whole = Math.Floor(seconds);
        long nanoseconds = Math.Min(999_999_999, (long)Math.Round((seconds - whole) * 1e9));
        return new AuthTime { secs = (long)whole, nsecs = nanoseconds };
    }
}
#pragma warning restore CA1707, IDE1006

namespace RosSharp.Tests.RealRos1;

using System;
using Xunit;

/// <summary>
/// A fact that needs a real ROS 1 rosbridge_server: it runs only when
/// <see cref="RealRos1.UriVariable"/> names one, and is reported as skipped otherwise (see
/// <see cref="RealRos1.SkipReason"/>).
/// </summary>
[AttributeUsage(AttributeTargets.Method, AllowMultiple = false)]
public sealed class RealRos1FactAttribute : FactAttribute
{
    /// <summary>Skips unless a real bridge is named; with <paramref name="needsRig"/>, also unless the rig script is.</summary>
    public RealRos1FactAttribute(bool needsRig = false)
    {
        Skip = RealRos1.SkipReason(needsRig);
        Timeout = RealRos1.TestTimeoutMilliseconds;
    }
}

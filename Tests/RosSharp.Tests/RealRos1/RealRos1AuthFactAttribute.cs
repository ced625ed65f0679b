namespace RosSharp.Tests.RealRos1;

using System;
using Xunit;

/// <summary>
/// A fact that needs a real ROS 1 rosbridge_server running with authentication: it runs only when
/// <see cref="RealRos1.UriVariable"/> names the bridge and <see cref="RealRos1.SecretVariable"/>
/// holds its secret, and is reported as skipped otherwise.
/// </summary>
[AttributeUsage(AttributeTargets.Method, AllowMultiple = false)]
public sealed class RealRos1AuthFactAttribute : FactAttribute
{
    /// <summary>Skips unless an authenticating bridge is named; with <paramref name="needsRig"/>, also unless the rig script is (to restart the bridge).</summary>
    public RealRos1AuthFactAttribute(bool needsRig = false)
    {
        Skip = RealRos1.SkipReason(needsRig, authenticated: true)
            ?? (RealRos1.Secret is null ? $"needs a real ROS 1 rosbridge with authentication on: set {RealRos1.SecretVariable} to its secret" : null);
        Timeout = RealRos1.TestTimeoutMilliseconds;
    }
}

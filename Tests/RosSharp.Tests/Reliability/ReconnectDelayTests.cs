namespace RosSharp.Tests.Reliability;

using System;
using RosSharp.RosBridgeClient;
using Xunit;

/// <summary>The waits between reconnect attempts, computed from the options alone.</summary>
[TestKind(Kind.Unit)]
public class ReconnectDelayTests
{
    [Theory]
    [InlineData(1, 100, 100)]
    [InlineData(2, 200, 200)]
    [InlineData(5, 1000, 1000)]
    public void Each_wait_doubles_up_to_the_maximum_and_jitter_only_shortens_it(int attempt, double nominalMs, double expectedAtZeroJitterMs)
    {
        ReconnectOptions policy = ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(100), MaxDelay = TimeSpan.FromSeconds(1), Jitter = 0.5 };

        Assert.Equal(expectedAtZeroJitterMs, policy.DelayBefore(attempt, 0).TotalMilliseconds, 3);
        Assert.Equal(nominalMs * 0.5, policy.DelayBefore(attempt, 1).TotalMilliseconds, 3);
    }
}

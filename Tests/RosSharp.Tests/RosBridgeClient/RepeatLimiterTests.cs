namespace RosSharp.Tests.RosBridgeClient;

using System;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeClient.Internal;
using Xunit;

[TestKind(Kind.Unit)]
public class RepeatLimiterTests
{
    private static readonly TimeSpan Interval = TimeSpan.FromSeconds(10);

    private TimeSpan now = TimeSpan.FromHours(1);

    [Fact]
    public void A_burst_logs_its_first_line_and_the_next_one_after_the_interval_comes_with_the_exact_count()
    {
        var limiter = new RepeatLimiter(Interval, () => now);

        Assert.True(limiter.Admit("Skipped a fragment", out string? summary));
        Assert.Null(summary);
        for (int n = 0; n < 9_999; n++)
        {
            now += TimeSpan.FromMilliseconds(0.5);
            Assert.False(limiter.Admit("Skipped a fragment", out summary));
            Assert.Null(summary);
        }

        now += Interval;
        Assert.True(limiter.Admit("Skipped a fragment", out summary));
        Assert.Equal("Skipped a fragment: … and 9999 more like it in the last 10 s.", summary);

        // The second burst is held back again, counted afresh.
        Assert.False(limiter.Admit("Skipped a fragment", out _));
        Assert.False(limiter.Admit("Skipped a fragment", out _));
        Assert.Equal(new[] { "Skipped a fragment: … and 2 more like it in the last 10 s." }, limiter.Flush());
        Assert.Empty(limiter.Flush());
    }

    [Fact]
    public void Kinds_are_counted_apart()
    {
        var limiter = new RepeatLimiter(Interval, () => now);

        Assert.True(limiter.Admit("a", out _));
        Assert.True(limiter.Admit("b", out _));
        Assert.False(limiter.Admit("a", out _));
        Assert.False(limiter.Admit("a", out _));
        Assert.False(limiter.Admit("b", out _));

        Assert.Equal(new[] { "a: … and 2 more like it in the last 10 s.", "b: … and 1 more like it in the last 10 s." }, limiter.Flush());
    }

    [Fact]
    public void A_kind_quiet_for_the_interval_logs_at_once_without_a_summary()
    {
        var limiter = new RepeatLimiter(Interval, () => now);

        Assert.True(limiter.Admit("a", out _));
        now += Interval;
        Assert.True(limiter.Admit("a", out string? summary));
        Assert.Null(summary);
        Assert.Empty(limiter.Flush());
    }

    [Fact]
    public void A_zero_interval_logs_every_warning()
    {
        var limiter = new RepeatLimiter(TimeSpan.Zero, () => now);

        for (int n = 0; n < 100; n++)
        {
            Assert.True(limiter.Admit("a", out string? summary));
            Assert.Null(summary);
        }

        Assert.Empty(limiter.Flush());
    }
}

namespace RosSharp.Tests.Actions;

using System;
using System.Text.RegularExpressions;
using RosSharp.RosBridgeClient.Actions.Core;
using Xunit;

[TestKind(Kind.Unit)]
public class GoalIdsTests
{
    [Fact]
    public void Two_sources_minting_at_the_same_instant_give_different_ids_that_stay_readable()
    {
        // Each process has its own source; two that start their counters together must still not
        // collide, since the real ROS 2 bridge keeps one goal table for every connection.
        var now = new DateTime(2026, 12, 15, 20, 0, 0, DateTimeKind.Utc);
        var first = new GoalIds();
        var second = new GoalIds();

        string a = first.Next(now);
        string b = second.Next(now);
        string again = first.Next(now);

        Assert.NotEqual(a, b);
        Assert.NotEqual(a, again);
        Match shape = Regex.Match(a, "^rossharp_(?<token>[0-9a-f]{32})-1-(?<secs>[0-9]+\\.[0-9]{6})$");
        Assert.True(shape.Success, a);
        Assert.Equal((now - DateTime.UnixEpoch).TotalSeconds.ToString("0.000000", System.Globalization.CultureInfo.InvariantCulture), shape.Groups["secs"].Value);
        Assert.StartsWith(a.Substring(0, a.IndexOf('-', StringComparison.Ordinal)) + "-2-", again);
    }
}

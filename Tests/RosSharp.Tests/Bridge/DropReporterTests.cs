namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using Microsoft.Extensions.Time.Testing;
using RosSharp.Bridge;
using Xunit;

// How a client that does not keep up learns what it lost: the first drop at once, the rest of a
// burst once the interval has passed (by the reporter's own timer, with no drop to trigger it),
// and what is left at the end only in the log.
[TestKind(Kind.Unit)]
public class DropReporterTests
{
    private static readonly TimeSpan Interval = TimeSpan.FromSeconds(10);

    private readonly FakeTimeProvider clock = new();
    private readonly RecordingLoggerProvider log = new();
    private readonly List<string> toldClient = new();
    private long dropped;

    [Fact]
    public void The_first_drop_is_told_at_once_and_the_rest_of_its_burst_when_the_interval_has_passed()
    {
        DropReporter reporter = Reporter();

        dropped = 3;
        reporter.Dropped();
        Assert.Equal(new[] { "Dropped 3 topic and feedback messages to this client (3 in all)" }, toldClient.Select(Head));
        Assert.Single(log.Warnings);

        dropped = 5;
        reporter.Dropped();
        dropped = 9;
        reporter.Dropped();
        clock.Advance(Interval - TimeSpan.FromMilliseconds(1));
        Assert.Single(toldClient);

        // No further drop comes: the timer armed by the burst tells its last six all the same.
        clock.Advance(TimeSpan.FromMilliseconds(1));
        Assert.Equal("Dropped 6 topic and feedback messages to this client (9 in all)", Head(toldClient[^1]));
        Assert.Equal(2, toldClient.Count);
        Assert.Equal(2, log.Warnings.Count);
        Assert.Contains("dropped 6 topic and feedback messages (9 in all) as its send queue of 1000 bytes was full", log.Warnings.Last(), StringComparison.Ordinal);
    }

    [Fact]
    public void Stop_logs_the_count_not_yet_told_and_the_timer_tells_nothing_after_it()
    {
        DropReporter reporter = Reporter();
        dropped = 1;
        reporter.Dropped();
        dropped = 5;
        reporter.Dropped();

        reporter.Stop();
        Assert.Single(toldClient);
        Assert.Equal(2, log.Warnings.Count);
        Assert.Contains("dropped 4 topic and feedback messages (5 in all)", log.Warnings.Last(), StringComparison.Ordinal);

        dropped = 7;
        reporter.Dropped();
        clock.Advance(Interval * 3);
        Assert.Single(toldClient);
        Assert.Equal(2, log.Warnings.Count);
    }

    [Fact]
    public void A_drop_after_a_quiet_interval_is_told_at_once_and_nothing_is_told_twice()
    {
        DropReporter reporter = Reporter();
        dropped = 2;
        reporter.Dropped();
        clock.Advance(Interval * 2);
        Assert.Single(toldClient); // nothing new came, so the timer was never armed

        dropped = 3;
        reporter.Dropped();
        Assert.Equal("Dropped 1 topic and feedback messages to this client (3 in all)", Head(toldClient[^1]));
        reporter.Stop();
        Assert.Equal(2, log.Warnings.Count); // Stop has nothing left to log
    }

    // The client's text up to its explanation, which does not vary.
    private static string Head(string text) => text[..text.IndexOf(':', StringComparison.Ordinal)];

    private DropReporter Reporter() =>
        new(number: 7, remote: "test", maxSendQueueBytes: 1000, () => dropped, toldClient.Add, log.CreateLogger("bridge"), Interval, clock);
}

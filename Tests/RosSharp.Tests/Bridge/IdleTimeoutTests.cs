namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using Microsoft.Extensions.Time.Testing;
using RosSharp.Bridge;
using Xunit;

// A connection's idle timeout counts the quiet from the last frame the client sent, not from
// when the timer was started or last fired.
[TestKind(Kind.Unit)]
public class IdleTimeoutTests
{
    private static readonly TimeSpan Timeout = TimeSpan.FromSeconds(10);
    private static readonly TimeSpan Tick = TimeSpan.FromMilliseconds(1);

    private readonly FakeTimeProvider clock = new();
    private readonly List<TimeSpan> idle = new();

    [Fact]
    public void A_client_that_sends_nothing_for_the_timeout_is_idle_once()
    {
        var timeout = new IdleTimeout(Timeout, clock);
        using IDisposable? timer = timeout.Start(idle.Add);

        clock.Advance(Timeout - Tick);
        Assert.Empty(idle);
        clock.Advance(Tick);
        Assert.Equal(new[] { Timeout }, idle);

        clock.Advance(Timeout * 3);
        Assert.Single(idle);
    }

    [Fact]
    public void A_frame_inside_the_timeout_moves_the_deadline_to_a_full_timeout_after_it()
    {
        var timeout = new IdleTimeout(Timeout, clock);
        using IDisposable? timer = timeout.Start(idle.Add);

        clock.Advance(TimeSpan.FromSeconds(6));
        timeout.Received();
        clock.Advance(TimeSpan.FromSeconds(4)); // the timer fires and looks again in 6 s
        Assert.Empty(idle);

        clock.Advance(TimeSpan.FromSeconds(6) - Tick);
        Assert.Empty(idle);
        clock.Advance(Tick);
        Assert.Single(idle);
    }

    [Fact]
    public void A_stopped_timeout_and_one_of_none_never_call()
    {
        var stopped = new IdleTimeout(Timeout, clock);
        stopped.Start(idle.Add)!.Dispose();

        var none = new IdleTimeout(null, clock);
        Assert.Null(none.Start(idle.Add));

        clock.Advance(Timeout * 3);
        Assert.Empty(idle);
    }
}

namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// A bridge repeating bad input without bound (a fragment bomb) costs the client's log a few
/// lines per kind, not one per frame, and the count of those held back is logged, exactly.
/// </summary>
[TestKind(Kind.Integration)]
public class RepeatedWarningTests : LoopbackSocketTest
{
    private const int Fragments = 10_000;

    public RepeatedWarningTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Fact]
    public async Task Ten_thousand_malformed_fragments_log_one_line_and_at_close_a_summary_with_the_exact_count()
    {
        var lines = new ConcurrentQueue<string>();
        // Not RecordTo: ten thousand lines in the test output would be the flood this guards against.
        await using LoopbackSession session = await StartAsync("net", "microsoft", o => o with { Log = lines.Enqueue });
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/after_the_bomb");
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<Std.String>(topic, m => received.Enqueue(m.data));
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 1, "the subscription to reach the bridge", Bound);

        for (int n = 0; n < Fragments; n++)
        {
            // No 'data': each one is skipped with a warning of the same kind.
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "fragment", id = "bomb" + n, num = 0, total = 2 }));
        }

        for (int n = 0; n < 3; n++)
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "teleport_" + n }));
        }

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "after" } }));
        await Poll.UntilAsync(() => !received.IsEmpty, "the message after the bomb", Bound);

        Assert.Single(lines, l => l.StartsWith("Skipped a fragment: ", StringComparison.Ordinal));
        // Another kind is not merged into the fragments' count: its first line went out too.
        Assert.Single(lines, l => l.Contains("with the unknown op 'teleport_0'", StringComparison.Ordinal));
        Assert.DoesNotContain(lines, l => l.Contains("teleport_1", StringComparison.Ordinal) || l.Contains("teleport_2", StringComparison.Ordinal));
        Assert.DoesNotContain(lines, l => l.Contains("more like it", StringComparison.Ordinal));

        await socket.CloseAsync();

        Assert.Single(lines, l => l == $"Skipped a fragment with an unusable id: … and {Fragments - 1} more like it in the last 10 s.");
        Assert.Single(lines, l => l == "Skipped a message with an unknown op: … and 2 more like it in the last 10 s.");
        Assert.InRange(lines.Count(l => l.Contains("fragment", StringComparison.Ordinal)), 2, 2);
    }

    [Fact]
    public async Task A_thousand_identical_status_errors_log_one_line_and_a_count_while_the_event_sees_every_one()
    {
        const int Statuses = 1_000;
        var lines = new ConcurrentQueue<string>();
        await using LoopbackSession session = await StartAsync("net", "microsoft", o => o with { Log = lines.Enqueue });
        (LoopbackBridge bridge, RosSocket socket) = session;
        int seen = 0;
        socket.StatusReceived += (_, status) => System.Threading.Interlocked.Increment(ref seen);
        for (int n = 0; n < Statuses; n++)
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "status", level = "error", msg = "publish: no such topic" }));
        }

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "status", level = "warning", msg = "another level" }));
        await Poll.UntilAsync(() => System.Threading.Volatile.Read(ref seen) == Statuses + 1, "every status to reach the event", Bound);

        Assert.Single(lines, l => l == "rosbridge error: publish: no such topic");
        // Another level is its own kind: its first line is not held back behind the errors.
        Assert.Single(lines, l => l == "rosbridge warning: another level");
        Assert.DoesNotContain(lines, l => l.Contains("more like it", StringComparison.Ordinal));

        await socket.CloseAsync();

        Assert.Single(lines, l => l == $"rosbridge error: … and {Statuses - 1} more like it in the last 10 s.");
        Assert.InRange(lines.Count(l => l.StartsWith("rosbridge error", StringComparison.Ordinal)), 2, 2);
    }

    [Fact]
    public async Task With_a_zero_interval_every_warning_is_logged()
    {
        var lines = new ConcurrentQueue<string>();
        await using LoopbackSession session = await StartAsync("net", "microsoft", o => o with { Log = lines.Enqueue, RepeatedWarningInterval = TimeSpan.Zero });
        (LoopbackBridge bridge, RosSocket socket) = session;
        for (int n = 0; n < 5; n++)
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "fragment", id = "z" + n, num = 0, total = 2 }));
        }

        await Poll.UntilAsync(() => lines.Count(l => l.StartsWith("Skipped a fragment: ", StringComparison.Ordinal)) == 5, "five fragment warnings", Bound);
        await socket.CloseAsync();
        Assert.DoesNotContain(lines, l => l.Contains("more like it", StringComparison.Ordinal));
    }
}

namespace RosSharp.Tests.Actions.Ros1;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.Tests.Support.Ros1;
using Microsoft.Extensions.Time.Testing;
using Xunit;
using static RosSharp.Tests.Support.Ros1.FibonacciActions;

/// <summary>
/// The ROS 1 server's status arrays under a burst of goals, as a subscriber on the wire sees them
/// in arrival order with the results: folded into few arrays, and never a goal's older state after
/// its end.
/// </summary>
[TestKind(Kind.Integration)]
public class StatusPublicationTests(RelayFixture fixture) : IClassFixture<RelayFixture>
{
    private const string ActionType = "actionlib_tutorials/FibonacciAction";

    [Fact]
    public async Task A_burst_of_goals_within_one_interval_is_one_status_array_and_one_after_it()
    {
        string name = RelayFixture.UniqueActionName("coalesced");
        RosSocket serverSocket = await fixture.ConnectAsync();
        // The server's clock stands still until the test moves it: the coalescing interval lasts
        // until then. The periodic array once an hour: every array here is one published on change.
        var clock = new FakeTimeProvider();
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            serverSocket, name, goal => Task.FromResult(Result(goal.Goal.order)), ActionServerOptions.Default with { StatusPeriod = TimeSpan.FromHours(1), Clock = clock });
        server.Start();
        Recorder wire = Recorder.Start(await fixture.ConnectAsync(), name);
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await Eventually.TrueAsync(
            () =>
            {
                server.PublishStatus();
                return wire.Arrays > 0 && !peer.Statuses.IsEmpty;
            },
            "the recorder and the peer hear the server");

        const int Goals = 50;
        for (int i = 0; i < Goals; i++)
        {
            peer.SendGoal($"burst_{i}", ActionlibPeer.Stamp(DateTime.UtcNow), i + 1);
        }

        await Eventually.TrueAsync(() => wire.Results == Goals, "every result arrives");

        // 100 transitions (accepted, succeeded) while the interval lasted: the first change's array
        // only (arrays before the burst list none of its goals).
        Assert.Equal(1, wire.ArraysListing("burst_"));
        clock.Advance(TimeSpan.FromMilliseconds(50));
        await Eventually.TrueAsync(() => wire.ArraysListing("burst_") == 2, "the folded array after the interval");
        GoalStatus[] last = wire.LastArray!;
        Assert.Equal(Goals, last.Count(s => s.goal_id.id.StartsWith("burst_", StringComparison.Ordinal) && s.status == GoalStatus.SUCCEEDED));
    }

    [Fact]
    public async Task Under_a_burst_no_array_shows_a_goal_in_an_older_state_than_its_result_or_an_earlier_array()
    {
        string name = RelayFixture.UniqueActionName("never_stale");
        await using ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult> server = Server(await fixture.ConnectAsync(), name, async goal =>
        {
            // Goals end at different moments, so arrays catch them in every state.
            await Task.Delay(goal.Goal.order % 7 * 5, goal.CancellationToken);
            goal.PublishFeedback(Feedback(goal.Goal.order));
            return Result(goal.Goal.order);
        });
        Recorder wire = Recorder.Start(await fixture.ConnectAsync(), name);
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await Eventually.TrueAsync(() => wire.Arrays > 0, "the recorder hears the server");
        await peer.WaitForServerAsync();

        const int Goals = 200;
        for (int i = 0; i < Goals; i++)
        {
            peer.SendGoal($"stale_{i}", ActionlibPeer.Stamp(DateTime.UtcNow), i + 1);
            if (i % 50 == 49)
            {
                peer.Cancel($"stale_{i - 3}", ActionlibPeer.Stamp(DateTime.UnixEpoch));
            }
        }

        await Eventually.TrueAsync(() => wire.Results == Goals, "every result arrives");
        int arraysAtTheEnd = wire.Arrays;
        await Eventually.TrueAsync(() => wire.Arrays > arraysAtTheEnd, "an array after the last result");

        var ended = new HashSet<string>(StringComparer.Ordinal);
        foreach (Recorder.Event e in wire.Events)
        {
            if (e.Result is { } result)
            {
                ended.Add(result.goal_id.id);
                continue;
            }

            foreach (GoalStatus status in e.Array!.Where(s => s.goal_id.id.StartsWith("stale_", StringComparison.Ordinal)))
            {
                bool terminal = status.status is GoalStatus.SUCCEEDED or GoalStatus.PREEMPTED or GoalStatus.RECALLED or GoalStatus.ABORTED or GoalStatus.REJECTED;
                Assert.False(ended.Contains(status.goal_id.id) && !terminal, $"goal {status.goal_id.id} listed {status.status} after its end");
                if (terminal)
                {
                    ended.Add(status.goal_id.id);
                }
            }
        }

        Assert.Equal(Goals, ended.Count);
    }

    /// <summary>What a subscriber on the wire hears of the action, status arrays and results, in one order.</summary>
    private sealed class Recorder
    {
        private readonly object gate = new();
        private readonly List<Event> events = new();

        public int Arrays
        {
            get
            {
                lock (gate)
                {
                    return events.Count(e => e.Array is not null);
                }
            }
        }

        public int Results
        {
            get
            {
                lock (gate)
                {
                    return events.Count(e => e.Result is not null);
                }
            }
        }

        public int ArraysListing(string prefix)
        {
            lock (gate)
            {
                return events.Count(e => e.Array?.Any(s => s.goal_id.id.StartsWith(prefix, StringComparison.Ordinal)) == true);
            }
        }

        public GoalStatus[]? LastArray
        {
            get
            {
                lock (gate)
                {
                    return events.LastOrDefault(e => e.Array is not null)?.Array;
                }
            }
        }

        public Event[] Events
        {
            get
            {
                lock (gate)
                {
                    return events.ToArray();
                }
            }
        }

        public static Recorder Start(RosSocket socket, string name)
        {
            var recorder = new Recorder();
            // One queue for both topics: handled in the order they arrived on the connection.
            var queue = new SerialQueue(socket.LogSink, "status recorder");
            socket.Subscribe<GoalStatusArray>(name + "/status", GoalStatusArray.RosMessageName, a => recorder.Add(new Event(a.status_list, null)), queue_length: 0, queue: queue);
            socket.Subscribe<FibonacciActionResult>(name + "/result", ActionType + "Result", r => recorder.Add(new Event(null, r.status)), queue_length: 0, queue: queue);
            return recorder;
        }

        private void Add(Event e)
        {
            lock (gate)
            {
                events.Add(e);
            }
        }

        public sealed record Event(GoalStatus[]? Array, GoalStatus? Result);
    }
}

namespace RosSharp.Tests.EndToEnd;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Support.Dialects;
using Xunit;

// Fibonacci goals of both ROS generations through the embedded bridge over real WebSockets, where
// the two behave alike: our reference-face server and an async-face client. What differs by
// generation (the status a cancel or a lost server ends with, how soon a loss is noticed) is the
// dialect's to say; what only one generation does stays in Ros1ActionTests and Ros2ActionTests.
[TestKind(Kind.Integration)]
public class FibonacciActionTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(10);

    public static IEnumerable<object[]> DialectsAndOrders() =>
        from dialect in new[] { "ros1", "ros2" }
        from order in new object[][]
        {
            new object[] { 1, new[] { 0, 1 } },
            new object[] { 5, new[] { 0, 1, 1, 2, 3, 5 } },
            new object[] { 46, null! },
        }
        select new[] { dialect }.Concat(order).ToArray();

    [Theory]
    [MemberData(nameof(DialectsAndOrders))]
    public async Task A_goal_succeeds_with_the_whole_sequence_and_feedback_in_order(string dialect, int order, int[]? expected)
    {
        FibonacciDialect ros = FibonacciDialect.Of(dialect);
        await using var session = await BridgeSession.StartAsync();
        await using FibonacciDialectClient client = await StartAsync(ros, session, await session.ConnectAsync(), TimeSpan.Zero, NewtonsoftSerializer.Instance);

        var feedback = new ConcurrentQueue<int[]>();
        FibonacciDialectGoal goal = await client.SendGoalAsync(order, feedback.Enqueue);
        FibonacciDialectResult result = await goal.GetResultAsync(Limit);

        Assert.Equal(ros.Succeeded, result.Status);
        Assert.Null(result.Error);
        Assert.Equal(order + 1, result.Sequence!.Length);
        if (expected is not null)
        {
            Assert.Equal(expected, result.Sequence);
        }
        else
        {
            Assert.Equal(1_836_311_903, result.Sequence[^1]);
        }

        // One feedback per term after the first, each one term longer than the last.
        Assert.Equal(Enumerable.Range(2, order).ToArray(), feedback.Select(f => f.Length).ToArray());
        Assert.Equal(ros.Succeeded, goal.Status);
    }

    [Theory]
    [InlineData("ros1")]
    [InlineData("ros2")]
    public async Task Cancel_in_the_middle_ends_the_goal_preempted_or_canceled_with_the_partial_sequence(string dialect)
    {
        // The embedded bridge relays this cancel while the goal runs. The real ROS 2 bridge (2.1)
        // runs send_action_goal on the connection's only inbound thread unless started with
        // send_action_goals_in_new_thread:=true, and then reads the cancel only after the goal ended.
        FibonacciDialect ros = FibonacciDialect.Of(dialect);
        await using var session = await BridgeSession.StartAsync();
        await using FibonacciDialectClient client = await StartAsync(ros, session, await session.ConnectAsync(), TimeSpan.FromMilliseconds(50));

        var thirdFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        int seen = 0;
        FibonacciDialectGoal goal = await client.SendGoalAsync(40, _ =>
        {
            if (Interlocked.Increment(ref seen) == 3)
            {
                thirdFeedback.TrySetResult(true);
            }
        });
        await thirdFeedback.Task.WaitAsync(Limit);
        await goal.CancelAsync();
        FibonacciDialectResult result = await goal.GetResultAsync(Limit);

        Assert.Equal(ros.CanceledWhileRunning, result.Status);
        int[] partial = result.Sequence!;
        Assert.InRange(partial.Length, 4, 40);
        Assert.Equal(FibonacciSequence.Of(partial.Length - 1), partial);
    }

    [Theory]
    [InlineData("ros1")]
    [InlineData("ros2")]
    public async Task When_the_server_disconnects_mid_goal_the_goal_ends_lost_or_aborted_with_a_reason(string dialect)
    {
        FibonacciDialect ros = FibonacciDialect.Of(dialect);
        await using var session = await BridgeSession.StartAsync();
        RosSocket serverSocket = await session.ConnectAsync();
        await using FibonacciDialectClient client = await StartAsync(ros, session, serverSocket, TimeSpan.FromMilliseconds(100));
        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        FibonacciDialectGoal goal = await client.SendGoalAsync(40, _ => firstFeedback.TrySetResult(true));
        await firstFeedback.Task.WaitAsync(Limit);

        await serverSocket.CloseAsync();
        FibonacciDialectResult result = await goal.GetResultAsync(ros.ServerGoneNoticedWithin);

        Assert.Equal(ros.ServerGone, result.Status);
        Assert.False(string.IsNullOrWhiteSpace(result.Error));
    }

    /// <summary>Our reference-face server on <paramref name="serverSocket"/> taking <paramref name="step"/> per term, and a client on a socket of its own (with <paramref name="serializer"/>) that can reach it.</summary>
    private static async Task<FibonacciDialectClient> StartAsync(FibonacciDialect ros, BridgeSession session, RosSocket serverSocket, TimeSpan step, ISerializer? serializer = null)
    {
        string name = BridgeSession.UniqueName("fibonacci");
        await ros.StartServerAsync(serverSocket, name, step);
        return await ros.ConnectClientAsync(await session.ConnectAsync(serializer), name, Limit);
    }
}

namespace RosSharp.Tests.Interop;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Tests.Bridge;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Support.Dialects;
using Xunit;

// Our async-face client of either ROS generation against roslibjs's Fibonacci server of the same
// generation, through the embedded bridge, where the two behave alike. What only one generation
// does stays in Ros1ActionInteropTests and Ros2ActionInteropTests.
[Collection(InteropCollection.Name)]
[TestKind(Kind.Interop)]
public class FibonacciActionInteropTests
{
    private static readonly TimeSpan Limit = NodePeer.Limit;

    [Theory]
    [InlineData("ros1")]
    [InlineData("ros2")]
    public async Task Our_client_goal_to_a_roslibjs_server_succeeds_with_its_feedback_and_sequence(string dialect)
    {
        FibonacciDialect ros = FibonacciDialect.Of(dialect);
        RoslibjsFibonacciServer roslibjs = RoslibjsFibonacciServer.Of(dialect);
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await roslibjs.StartAsync(run, "succeed");
        await using FibonacciDialectClient client = await ros.ConnectClientAsync(await run.ConnectAsync(), run.Name, Limit);

        var feedback = new ConcurrentQueue<int[]>();
        FibonacciDialectGoal goal = await client.SendGoalAsync(6, feedback.Enqueue);
        FibonacciDialectResult result = await goal.GetResultAsync(Limit);

        Assert.Equal(ros.Succeeded, result.Status);
        Assert.Null(result.Error);
        Assert.Equal(FibonacciSequence.Of(6), result.Sequence);
        Assert.Equal(new[] { 2, 3, 4, 5, 6, 7 }, feedback.Select(f => f.Length));
        JsonElement received = await server.NextAsync("goal");
        Assert.Equal(6, roslibjs.OrderOf(received));
        roslibjs.AssertGoalId(received, goal.GoalId, run.Name);
        roslibjs.AssertEndGoalId(await server.EndsWithAsync("succeeded"), goal.GoalId);
        run.AssertBridgeLoggedNoErrors();
    }
}

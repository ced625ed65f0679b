namespace RosSharp.Tests.Interop;

extern alias ros2;

using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Bridge;
using Xunit;
using Ros1Status = RosSharp.RosBridgeClient.MessageTypes.Actionlib.GoalStatus;

// roslibjs on both ends, our bridge between: it relays what roslibjs's clients and servers
// expect of rosbridge. This also proves the ROS 1 peers that the tests against our ROS 1 dialect use.
[Collection(InteropCollection.Name)]
[TestKind(Kind.Interop)]
public class RoslibjsPairTests
{
    [Fact]
    public async Task A_roslibjs_ROS_2_goal_reaches_a_roslibjs_server_and_succeeds()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await run.StartReadyPeerAsync("ros2-action-server.mjs", "--action", run.Name, "--mode", "succeed");

        NodePeer client = await run.StartPeerAsync("ros2-action-client.mjs", "--action", run.Name, "--order", "7");
        List<JsonElement> events = await client.ReadThroughAsync("action_result");

        Assert.Equal(FibonacciSequence.Of(7), events.OfKind("result").Single().Ints("values", "sequence"));
        Assert.Equal(Enumerable.Range(2, 7), events.OfKind("feedback").Select(e => e.Ints("values", "partial_sequence").Length));
        Assert.Equal((int)ActionStatus.STATUS_SUCCEEDED, events[^1].At("status").GetInt32());
        Assert.Equal(7, (await server.NextAsync("goal")).At("args", "order").GetInt32());
        await server.EndsWithAsync("succeeded");
        await client.ExitsCleanlyAsync();
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task A_roslibjs_ROS_2_cancel_reaches_a_roslibjs_server_and_the_goal_ends_canceled()
    {
        // The embedded bridge relays this cancel while the goal runs. The real ROS 2 bridge (2.1)
        // runs send_action_goal on the connection's only inbound thread unless started with
        // send_action_goals_in_new_thread:=true, and then reads the cancel only after the goal ended.
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await run.StartReadyPeerAsync("ros2-action-server.mjs", "--action", run.Name, "--mode", "cancel");

        NodePeer client = await run.StartPeerAsync("ros2-action-client.mjs", "--action", run.Name, "--order", "7", "--cancel-after-feedback", "1");
        List<JsonElement> events = await client.ReadThroughAsync("action_result");

        Assert.Contains("Action was canceled", events.OfKind("failed").Single().Str("message"));
        Assert.Equal((int)ActionStatus.STATUS_CANCELED, events[^1].At("status").GetInt32());
        Assert.Equal(new[] { 0, 1 }, events[^1].Ints("values", "sequence"));
        await server.EndsWithAsync("canceled");
        await client.ExitsCleanlyAsync();
        run.AssertBridgeLoggedNoErrors();
    }

    [Theory]
    [InlineData("succeed", Ros1Status.SUCCEEDED, 5)]
    [InlineData("abort", Ros1Status.ABORTED, 2)]
    public async Task A_roslibjs_actionlib_goal_reaches_a_roslibjs_SimpleActionServer_and_ends_as_it_says(string mode, byte status, int resultLength)
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await run.StartReadyPeerAsync("ros1-simple-action-server.mjs", "--server", run.Name, "--mode", mode);

        NodePeer client = await run.StartPeerAsync("ros1-action-client.mjs", "--server", run.Name, "--order", "4");
        List<JsonElement> events = await client.ReadThroughAsync("result");

        string? goalId = events.OfKind("goal_sent").Single().Str("goal_id");
        Assert.StartsWith("goal_", goalId);
        // The goal is tracked by its id: active first, then the terminal status the result carries.
        Assert.Equal(new[] { (int)Ros1Status.ACTIVE, status }, events.OfKind("status").Select(e => e.At("status").GetInt32()));
        Assert.All(events.OfKind("status"), e => Assert.Equal(goalId, e.Str("goal_id")));
        Assert.Equal(status, events[^1].At("status").GetInt32());
        Assert.Equal(FibonacciSequence.Of(4)[..resultLength], events[^1].Ints("values", "sequence"));
        Assert.Equal(goalId, (await server.NextAsync("goal")).Str("goal_id"));
        Assert.Equal(goalId, (await server.EndsWithAsync(mode == "succeed" ? "succeeded" : "aborted")).Str("goal_id"));
        await client.ExitsCleanlyAsync();
        run.AssertBridgeLoggedNoErrors();
    }
}

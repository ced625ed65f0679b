namespace RosSharp.Tests.Interop;

using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.MessageTypes.Action;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Bridge;
using RosSharp.Tests.EndToEnd;
using Xunit;
using Ros1Status = RosSharp.RosBridgeClient.MessageTypes.Actionlib.GoalStatus;

// roslibjs on both ends, our bridge between: it relays what roslibjs's clients and servers
// expect of rosbridge. This also proves the ROS 1 peers that the tests against our ROS 1 dialect use.
public class RoslibjsPairTests
{
    [Fact]
    public async Task A_roslibjs_ROS_2_goal_reaches_a_roslibjs_server_and_succeeds()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await NodePeer.StartAsync("ros2-action-server.mjs", session.Bridge.Uri, "--action", name, "--mode", "succeed");
        await server.WhenReadyAsync();

        await using NodePeer client = await NodePeer.StartAsync("ros2-action-client.mjs", session.Bridge.Uri, "--action", name, "--order", "7");
        List<JsonElement> events = await client.ReadThroughAsync("action_result");

        Assert.Equal(FibonacciSequence.Of(7), events.OfKind("result").Single().Ints("values", "sequence"));
        Assert.Equal(Enumerable.Range(2, 7), events.OfKind("feedback").Select(e => e.Ints("values", "partial_sequence").Length));
        Assert.Equal((int)ActionStatus.STATUS_SUCCEEDED, events[^1].At("status").GetInt32());
        Assert.Equal(7, (await server.NextAsync("goal")).At("args", "order").GetInt32());
        await server.NextAsync("succeeded");
        await client.ExitsCleanlyAsync();
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task A_roslibjs_ROS_2_cancel_reaches_a_roslibjs_server_and_the_goal_ends_canceled()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await NodePeer.StartAsync("ros2-action-server.mjs", session.Bridge.Uri, "--action", name, "--mode", "cancel");
        await server.WhenReadyAsync();

        await using NodePeer client = await NodePeer.StartAsync("ros2-action-client.mjs", session.Bridge.Uri, "--action", name, "--order", "7", "--cancel-after-feedback", "1");
        List<JsonElement> events = await client.ReadThroughAsync("action_result");

        Assert.Contains("Action was canceled", events.OfKind("failed").Single().Str("message"));
        Assert.Equal((int)ActionStatus.STATUS_CANCELED, events[^1].At("status").GetInt32());
        Assert.Equal(new[] { 0, 1 }, events[^1].Ints("values", "sequence"));
        await server.NextAsync("canceled");
        await client.ExitsCleanlyAsync();
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }

    [Theory]
    [InlineData("succeed", Ros1Status.SUCCEEDED, 5)]
    [InlineData("abort", Ros1Status.ABORTED, 2)]
    public async Task A_roslibjs_actionlib_goal_reaches_a_roslibjs_SimpleActionServer_and_ends_as_it_says(string mode, byte status, int resultLength)
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await using NodePeer server = await NodePeer.StartAsync("ros1-simple-action-server.mjs", session.Bridge.Uri, "--server", name, "--mode", mode);
        await server.WhenReadyAsync();

        await using NodePeer client = await NodePeer.StartAsync("ros1-action-client.mjs", session.Bridge.Uri, "--server", name, "--order", "4");
        List<JsonElement> events = await client.ReadThroughAsync("result");

        string? goalId = events.OfKind("goal_sent").Single().Str("goal_id");
        Assert.StartsWith("goal_", goalId);
        // The goal is tracked by its id: active first, then the terminal status the result carries.
        Assert.Equal(new[] { (int)Ros1Status.ACTIVE, status }, events.OfKind("status").Select(e => e.At("status").GetInt32()));
        Assert.All(events.OfKind("status"), e => Assert.Equal(goalId, e.Str("goal_id")));
        Assert.Equal(status, events[^1].At("status").GetInt32());
        Assert.Equal(FibonacciSequence.Of(4)[..resultLength], events[^1].Ints("values", "sequence"));
        Assert.Equal(goalId, (await server.NextAsync("goal")).Str("goal_id"));
        Assert.Equal(goalId, (await server.NextAsync(mode == "succeed" ? "succeeded" : "aborted")).Str("goal_id"));
        await client.ExitsCleanlyAsync();
        await server.ExitsCleanlyAsync();
        Assert.Empty(session.BridgeErrors);
    }
}

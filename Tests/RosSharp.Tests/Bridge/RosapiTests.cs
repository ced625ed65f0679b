namespace RosSharp.Tests.Bridge;

using System;
using System.Diagnostics;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;
using Xunit;

// The bridge answers rosapi's /rosapi/action_servers (rosapi_msgs/srv/GetActionServers) as the
// rosapi node beside a real rosbridge does: service_response {values: {action_servers: [...]},
// result: true}, names fully qualified and sorted (rosapi/scripts/rosapi_node, proxy.py).
[TestKind(Kind.Integration)]
public class RosapiTests : IClassFixture<BridgeFixture>
{
    private readonly BridgeFixture bridge;

    public RosapiTests(BridgeFixture bridge)
    {
        this.bridge = bridge;
    }

    [Fact]
    public async Task Action_servers_lists_the_advertised_actions_fully_qualified_and_sorted()
    {
        string stem = Names.Unique("/listed");
        await using RawClient advertiser = await RawClient.ConnectAsync(bridge.Uri);
        await advertiser.SendAsync(new { op = "advertise_action", action = stem + "_b", type = "action_tutorials_interfaces/action/Fibonacci" });
        // A relative name is the root's, as rosbridge resolves it.
        await advertiser.SendAsync(new { op = "advertise_action", action = stem[1..] + "_a", type = "action_tutorials_interfaces/action/Fibonacci" });
        await advertiser.CaughtUpAsync();
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);

        JsonElement answer = await CallAsync(caller, "call-7");

        Assert.Equal("call-7", answer.Str("id"));
        Assert.Equal("/rosapi/action_servers", answer.Str("service"));
        Assert.True(answer.GetProperty("result").GetBoolean());
        string[] listed = ActionServers(answer);
        Assert.Equal(listed.OrderBy(n => n, StringComparer.Ordinal).ToArray(), listed);
        Assert.Equal(new[] { stem + "_a", stem + "_b" }, listed.Where(n => n.StartsWith(stem, StringComparison.Ordinal)).ToArray());
    }

    [Fact]
    public async Task An_unadvertised_action_leaves_the_list_at_once()
    {
        string action = Names.Unique("/withdrawn");
        await using RawClient advertiser = await RawClient.ConnectAsync(bridge.Uri);
        await advertiser.SendAsync(new { op = "advertise_action", action, type = "action_tutorials_interfaces/action/Fibonacci" });
        await advertiser.CaughtUpAsync();
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);
        Assert.Contains(action, ActionServers(await CallAsync(caller, "before")));

        await advertiser.SendAsync(new { op = "unadvertise_action", action });
        await advertiser.CaughtUpAsync();

        // Better than the real thing: the real rosapi keeps listing an action advertised through
        // rosbridge after unadvertise_action (rosbridge never destroys the ActionServer it made,
        // so its _action/feedback and _action/status topics stay in the graph).
        Assert.DoesNotContain(action, ActionServers(await CallAsync(caller, "after")));
    }

    [Fact]
    public async Task The_action_of_a_disconnected_advertiser_leaves_the_list()
    {
        string action = Names.Unique("/departed");
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);
        await using (RawClient advertiser = await RawClient.ConnectAsync(bridge.Uri))
        {
            await advertiser.SendAsync(new { op = "advertise_action", action, type = "action_tutorials_interfaces/action/Fibonacci" });
            await advertiser.CaughtUpAsync();
            Assert.Contains(action, ActionServers(await CallAsync(caller, "before")));
        }

        // The real rosapi would go on listing it here too; the bridge forgets it once the connection has gone.
        var clock = Stopwatch.StartNew();
        int round = 0;
        while (ActionServers(await CallAsync(caller, $"poll-{++round}")).Contains(action))
        {
            Assert.True(clock.Elapsed < Wait.Default, $"{action} is still listed {clock.Elapsed.TotalSeconds:0.#} s after its advertiser disconnected");
            await Task.Delay(10);
        }
    }

    [Fact]
    public async Task A_ROS_1_action_is_listed_while_all_five_of_its_actionlib_topics_are_in_use()
    {
        string action = Names.Unique("/actionlib");
        await using RawClient server = await RawClient.ConnectAsync(bridge.Uri);
        // An actionlib server's side: it publishes status, feedback and result and listens to goal and cancel.
        await server.SendAsync(new { op = "advertise", id = "status", topic = action + "/status", type = "actionlib_msgs/GoalStatusArray" });
        await server.SendAsync(new { op = "advertise", topic = action + "/feedback", type = "actionlib_tutorials/FibonacciActionFeedback" });
        await server.SendAsync(new { op = "advertise", topic = action + "/result", type = "actionlib_tutorials/FibonacciActionResult" });
        await server.SendAsync(new { op = "subscribe", topic = action + "/goal", type = "actionlib_tutorials/FibonacciActionGoal" });
        await server.CaughtUpAsync();
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);
        // Four of five is not an action to ROS 1 rosapi (proxy.py filter_action_servers).
        Assert.DoesNotContain(action, ActionServers(await CallAsync(caller, "four")));

        await server.SendAsync(new { op = "subscribe", topic = action + "/cancel", type = "actionlib_msgs/GoalID" });
        await server.CaughtUpAsync();
        Assert.Contains(action, ActionServers(await CallAsync(caller, "five")));

        await server.SendAsync(new { op = "unadvertise", id = "status", topic = action + "/status" });
        await server.CaughtUpAsync();
        Assert.DoesNotContain(action, ActionServers(await CallAsync(caller, "status gone")));
    }

    [Fact]
    public async Task With_rosapi_off_a_call_is_refused_as_for_any_service_nobody_offers()
    {
        await using RosBridgeServer plain = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, Rosapi = false });
        await using RawClient advertiser = await RawClient.ConnectAsync(plain.Uri);
        await advertiser.SendAsync(new { op = "advertise_action", action = Names.Unique("/served"), type = "action_tutorials_interfaces/action/Fibonacci" });
        await advertiser.CaughtUpAsync();
        await using RawClient caller = await RawClient.ConnectAsync(plain.Uri);

        JsonElement answer = await CallAsync(caller, "no-rosapi");

        // The real ROS 2 bridge answers a call to a service that does not exist with result false
        // and the reason as a string in values (call_service.py, _failure).
        Assert.Equal("no-rosapi", answer.Str("id"));
        Assert.False(answer.GetProperty("result").GetBoolean());
        Assert.Equal(JsonValueKind.String, answer.GetProperty("values").ValueKind);
    }

    private static async Task<JsonElement> CallAsync(RawClient caller, string id)
    {
        await caller.SendAsync(new { op = "call_service", id, service = "/rosapi/action_servers", args = new { } });
        return await caller.ExpectAsync("service_response");
    }

    private static string[] ActionServers(JsonElement answer) =>
        answer.GetProperty("values").GetProperty("action_servers").EnumerateArray().Select(name => name.GetString()!).ToArray();
}

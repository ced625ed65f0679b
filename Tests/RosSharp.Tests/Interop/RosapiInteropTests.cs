namespace RosSharp.Tests.Interop;

extern alias ros2;

using System;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.Tests.Bridge;
using Xunit;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionServer;

// rosapi's /rosapi/action_servers between roslibjs and us through the embedded bridge: roslibjs
// asks it as it asks a real rosapi (relative name, type rosapi/GetActionServers), and our ROS 2
// client's wait for a server sees a roslibjs server.
[Collection(InteropCollection.Name)]
[TestKind(Kind.Interop)]
public class RosapiInteropTests
{
    private static readonly TimeSpan Limit = NodePeer.Limit;

    [Fact]
    public async Task Roslibjs_getActionServers_lists_the_action_our_server_advertises()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        await run.StartFibonacciServerAsync((socket, log) => new FibonacciActionServer(run.Name, socket, log) { StepDelay = TimeSpan.Zero }.Initialize());

        JsonElement listed = (await run.RunPeerAsync("action-servers.mjs", "listed"))[^1];

        Assert.Contains(run.Name, listed.GetProperty("action_servers").EnumerateArray().Select(name => name.GetString()));
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task Our_ROS_2_client_waits_for_a_roslibjs_server_and_its_goal_then_succeeds()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await run.ConnectAsync(), run.Name);
        Assert.False(await client.WaitForServerAsync(TimeSpan.FromMilliseconds(200)).WaitAsync(Limit));

        await run.StartReadyPeerAsync("ros2-action-server.mjs", "--action", run.Name, "--mode", "succeed");

        Assert.True(await client.WaitForServerAsync(Limit).WaitAsync(Limit));
        GoalResult<FibonacciResult> result = await (await client.SendGoalAsync(new FibonacciGoal { order = 3 })).GetResultAsync(Limit);
        Assert.Equal(ActionStatus.STATUS_SUCCEEDED, result.Status);
        run.AssertBridgeLoggedNoErrors();
    }
}

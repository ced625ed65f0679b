namespace RosSharp.Tests.Actions.Core;

using System;
using System.Threading.Tasks;
using Microsoft.Extensions.Time.Testing;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actionlib;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;

/// <summary>
/// The ROS 1 client with its real wire (actionlib topics through a socket, to a scripted bridge)
/// on a fake clock: the waits for a server are the engine's decisions on that clock, not on the
/// machine's, so they hold to the millisecond however loaded the machine is.
/// </summary>
[TestKind(Kind.Integration)]
public sealed class Ros1ClientOnFakeClockTests : LoopbackSocketTest
{
    public Ros1ClientOnFakeClockTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Fact]
    public async Task An_unsent_goal_ends_LOST_at_the_server_timeout_on_the_clients_clock()
    {
        await using LoopbackSession session = await StartAsync("net");
        (LoopbackBridge bridge, RosSocket socket) = session;
        var clock = new FakeTimeProvider();
        string action = UniqueName.For("/fibonacci");
        (var client, var goal) = await SendAsync(socket, action, clock);

        await StepAsync(client, clock, TimeSpan.FromMilliseconds(900));
        Assert.False(goal.Result.IsCompleted, "within the server timeout");

        await StepAsync(client, clock, TimeSpan.FromMilliseconds(200));
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Bound);
        Assert.Equal(ActionStatus.LOST, result.Status);
        Assert.Equal($"no action server is publishing on {action}/status", result.StatusText);
    }

    [Fact]
    public async Task A_goal_goes_out_with_the_first_status_array_and_ends_LOST_after_five_server_timeouts_of_silence()
    {
        await using LoopbackSession session = await StartAsync("net");
        (LoopbackBridge bridge, RosSocket socket) = session;
        var clock = new FakeTimeProvider();
        string action = UniqueName.For("/fibonacci");
        (var client, var goal) = await SendAsync(socket, action, clock);
        await bridge.WaitForOpAsync("subscribe", op => op.GetProperty("topic").GetString() == action + "/status");

        await bridge.SendAsync(LoopbackBridge.ToJson(new
        {
            op = "publish",
            topic = action + "/status",
            msg = new { header = new { seq = 1, stamp = new { secs = 0, nsecs = 0 }, frame_id = "" }, status_list = Array.Empty<object>() },
        }));
        await bridge.WaitForOpAsync("publish", op => op.GetProperty("topic").GetString() == action + "/goal");

        await StepAsync(client, clock, TimeSpan.FromMilliseconds(4900));
        Assert.False(goal.Result.IsCompleted, "within the silence the watchdog allows");
        await StepAsync(client, clock, TimeSpan.FromMilliseconds(200));
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Bound);
        Assert.Equal(ActionStatus.LOST, result.Status);
        Assert.Equal($"the action server on {action} stopped publishing its status for 5 s", result.StatusText);
    }

    private static async Task<(ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>, GoalHandle<FibonacciFeedback, FibonacciResult>)> SendAsync(RosSocket socket, string action, FakeTimeProvider clock)
    {
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, action, null, clock);
        return (client, await client.SendGoalAsync(new FibonacciGoal { order = 3 }));
    }

    private static async Task StepAsync(ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client, FakeTimeProvider clock, TimeSpan by)
    {
        // The engine stamps what it handles with the clock: let it catch up before time moves.
        await client.Engine.WhenIdleAsync().WaitAsync(Bound);
        for (TimeSpan done = TimeSpan.Zero; done < by; done += TimeSpan.FromMilliseconds(50))
        {
            clock.Advance(by - done < TimeSpan.FromMilliseconds(50) ? by - done : TimeSpan.FromMilliseconds(50));
        }

        await client.Engine.WhenIdleAsync().WaitAsync(Bound);
    }
}

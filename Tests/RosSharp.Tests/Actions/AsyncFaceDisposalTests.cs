namespace RosSharp.Tests.Actions;

extern alias ros2;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using A2 = ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using Ros2Fib = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using Ros2Status = ros2::RosSharp.RosBridgeClient.Actionlib.ActionStatus;

/// <summary>Disposing an action client of the async face ends what it had in flight, over a socket to a scripted bridge.</summary>
[TestKind(Kind.Integration)]
public class AsyncFaceDisposalTests : LoopbackSocketTest
{
    public AsyncFaceDisposalTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Fact]
    public async Task Disposing_a_ROS_2_client_ends_its_goal_aborted_refuses_new_goals_and_ignores_the_late_result()
    {
        await using LoopbackSession session = await StartAsync("net");
        (LoopbackBridge bridge, RosSocket socket) = session;
        string action = UniqueName.For("/fibonacci");
        var client = new A2.ActionClient<Ros2Fib.FibonacciGoal, Ros2Fib.FibonacciFeedback, Ros2Fib.FibonacciResult>(socket, action);
        A2.GoalResult<Ros2Fib.FibonacciResult>? seen = null;
        A2.GoalHandle<Ros2Fib.FibonacciFeedback, Ros2Fib.FibonacciResult> goal = client.SendGoal(new Ros2Fib.FibonacciGoal { order = 3 }, onResult: r => seen = r);
        await bridge.WaitForOpAsync("send_action_goal");
        Assert.Equal(1, client.ActiveGoals);

        await client.DisposeAsync();

        A2.GoalResult<Ros2Fib.FibonacciResult> ended = await goal.GetResultAsync(Bound);
        Assert.Equal(Ros2Status.STATUS_ABORTED, ended.Status);
        Assert.Equal("the action client was disposed", ended.Error);
        Assert.Null(ended.StatusText);
        Assert.Same(ended, seen);
        Assert.Equal(0, client.ActiveGoals);
        Assert.Throws<ObjectDisposedException>(() => client.SendGoal(new Ros2Fib.FibonacciGoal { order = 1 }));

        // The server's answer after all: the goal keeps the end it had, and the callback saw one.
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "action_result", id = goal.GoalId, action, values = new { sequence = new[] { 0, 1, 1, 2 } }, status = 4, result = true }));
        await Poll.UntilAsync(() => socket.PendingActionGoals == 0, "the socket to take the late result", Bound);
        Assert.Equal(Ros2Status.STATUS_ABORTED, goal.Status);
        Assert.Same(ended, seen);
    }

}

namespace RosSharp.Tests.EndToEnd;

extern alias ros2;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using Xunit;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using ReferenceClient = RosSharp.RosBridgeClient.ReferenceSnippets.Ros2.FibonacciActionClient;
using ReferenceServer = RosSharp.RosBridgeClient.ReferenceSnippets.Ros2.FibonacciActionServer;

// The reference's own ROS 2 classes, compiled verbatim, working through the embedded bridge —
// including the parts where its engine failed: a hook that blocks (OnGoalCanceling Joins the
// worker) and an invalid goal.
[TestKind(Kind.Integration)]
public class ReferenceSnippetTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(15);

    [Fact]
    public async Task The_reference_server_serves_a_goal_to_the_reference_client()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        RosSocket serverSocket = await session.ConnectAsync();
        var server = new ReferenceServer(name, serverSocket, new Log(_ => { }));
        server.Initialize();
        await serverSocket.PingAsync();
        var client = new ReferenceClient(name, await session.ConnectAsync());
        client.Initialize();

        client.SetActionGoal(new FibonacciGoal { order = 2 });
        client.SendGoal();
        GoalResult<FibonacciResult> result = await client.Result!.WaitAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_SUCCEEDED, result.Status);
        Assert.True(client.lastResultSuccess);
        Assert.Equal("0, 1, 1", client.GetResultString());
        Assert.Equal("STATUS_SUCCEEDED", client.GetStatusString());
    }

    [Fact]
    public async Task The_reference_server_cancels_while_its_hook_blocks_on_the_worker()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        RosSocket serverSocket = await session.ConnectAsync();
        var server = new ReferenceServer(name, serverSocket, new Log(_ => { }));
        server.Initialize();
        await serverSocket.PingAsync();
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);
        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 20 }, _ => firstFeedback.TrySetResult(true));
        await firstFeedback.Task.WaitAsync(Limit);
        await goal.CancelAsync();
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_CANCELED, result.Status);
        Assert.Equal(new[] { 0, 1 }, result.Result!.sequence[..2]);
    }

    [Fact]
    public async Task An_invalid_goal_ends_promptly_as_aborted_at_the_client()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        RosSocket serverSocket = await session.ConnectAsync();
        var server = new ReferenceServer(name, serverSocket, new Log(_ => { }));
        server.Initialize();
        await serverSocket.PingAsync();
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 0 });
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(TimeSpan.FromSeconds(2));

        // The reference's OnGoalAborted Joins a worker that never started and throws; the goal
        // still ends, because the engine sends the result at the transition.
        Assert.Equal(ActionStatus.STATUS_ABORTED, result.Status);
    }

    [Fact]
    public async Task The_reference_ROS_1_console_example_polls_its_goal_to_success()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        RosSocket serverSocket = await session.ConnectAsync();
        var server = new RosSharp.Samples.Fibonacci.Ros1.FibonacciActionServer(name, serverSocket, new Log(_ => { })) { StepDelay = TimeSpan.Zero };
        server.Initialize();
        // The reference client sends its goal at once, and ROS 1 topics keep nothing for a
        // subscriber that is not there yet: the server's subscriptions must be in place first.
        await serverSocket.PingAsync();

        // The reference's console flow, verbatim: construct, SendGoal, poll goalStatus until
        // SUCCEEDED, print the result, close. It blocks, so it runs on its own thread.
        await Task.Run(() => RosSharp.RosBridgeClient.ReferenceSnippets.Ros1.FibonacciClientConsole.Main(session.Bridge.Uri.ToString(), name)).WaitAsync(Limit);
    }
}

namespace RosSharp.Tests.Support.Dialects;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using Xunit;
using RosSharp.RosBridgeClient.Actionlib;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros1.FibonacciActionServer;

/// <summary>ROS 1: actionlib's topics, the Samples' ROS 1 server and <see cref="ActionClient{TGoal, TFeedback, TResult}"/>.</summary>
internal sealed class Ros1FibonacciDialect : FibonacciDialect
{
    public static readonly Ros1FibonacciDialect Instance = new();

    private Ros1FibonacciDialect()
        : base("ros1", nameof(ActionStatus.SUCCEEDED), nameof(ActionStatus.PREEMPTED), nameof(ActionStatus.LOST), TimeSpan.FromSeconds(10))
    {
    }

    public override Task StartServerAsync(RosSocket socket, string name, TimeSpan step)
    {
        // The client waits for the status array (ConnectClientAsync), so no goal overtakes the advertisement.
        new FibonacciActionServer(name, socket, _ => { }) { StepDelay = step }.Initialize();
        return Task.CompletedTask;
    }

    public override async Task<FibonacciDialectClient> ConnectClientAsync(RosSocket socket, string name, TimeSpan limit)
    {
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, name);
        Assert.True(await client.WaitForServerAsync(limit), "the action server never published its status");
        return Wrap(client);
    }

    private static FibonacciDialectClient Wrap(ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client) =>
        new(client, async (order, feedback) => Wrap(await Task.FromResult(client.SendGoal(new FibonacciGoal { order = order }, f => feedback?.Invoke(f.sequence)))));

    private static FibonacciDialectGoal Wrap(GoalHandle<FibonacciFeedback, FibonacciResult> goal) => FibonacciDialectGoal.Of(
        goal.GoalId,
        () => goal.Status,
        () => goal.CancelAsync(),
        timeout => goal.GetResultAsync(timeout),
        (GoalResult<FibonacciResult> r) => new FibonacciDialectResult(r.Status.ToString(), r.Succeeded, r.Result?.sequence, r.Error));
}

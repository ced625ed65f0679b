namespace RosSharp.Tests.Support.Dialects;

extern alias ros2;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionServer;

/// <summary>ROS 2: rosbridge's action operations, the Samples' ROS 2 server and <see cref="ActionClient{TGoal, TFeedback, TResult}"/>.</summary>
internal sealed class Ros2FibonacciDialect : FibonacciDialect
{
    public static readonly Ros2FibonacciDialect Instance = new();

    private Ros2FibonacciDialect()
        : base("ros2", nameof(ActionStatus.STATUS_SUCCEEDED), nameof(ActionStatus.STATUS_CANCELED), nameof(ActionStatus.STATUS_ABORTED), TimeSpan.FromSeconds(1))
    {
    }

    public override async Task StartServerAsync(RosSocket socket, string name, TimeSpan step)
    {
        new FibonacciActionServer(name, socket, _ => { }) { StepDelay = step }.Initialize();
        // A client's goal must not overtake the advertisement on its way through the bridge.
        await socket.PingAsync();
    }

    public override Task<FibonacciDialectClient> ConnectClientAsync(RosSocket socket, string name, TimeSpan limit) =>
        Task.FromResult(Wrap(new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, name)));

    private static FibonacciDialectClient Wrap(ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client) =>
        new(client, async (order, feedback) => Wrap(await client.SendGoalAsync(new FibonacciGoal { order = order }, f => feedback?.Invoke(f.partial_sequence))));

    private static FibonacciDialectGoal Wrap(GoalHandle<FibonacciFeedback, FibonacciResult> goal) => FibonacciDialectGoal.Of(
        goal.GoalId,
        () => goal.Status,
        () => goal.CancelAsync(),
        timeout => goal.GetResultAsync(timeout),
        (GoalResult<FibonacciResult> r) => new FibonacciDialectResult(r.Status.ToString(), r.Succeeded, r.Result?.sequence, r.Error));
}

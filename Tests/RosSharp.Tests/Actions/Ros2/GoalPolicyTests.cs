namespace RosSharp.Tests.Actions.Ros2;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.Tests.EndToEnd;
using RosSharp.Tests.Support;
using Xunit;

// The ROS 2 server's goal policies (ActionServerOptions.Policy) through the embedded bridge:
// concurrent goals run side by side; queued ones (ROS#'s ROS 2 server) one at a time, in order,
// and one canceled while it waits ends canceled without reaching the handler.
[TestKind(Kind.Integration)]
public class GoalPolicyTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task Starting_a_stopped_server_is_refused_with_a_clear_error()
    {
        await using var session = await BridgeSession.StartAsync();
        RosSocket socket = session.Own(await session.ConnectAsync());
        var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            socket, BridgeSession.UniqueName("restart"), _ => Task.FromResult(new FibonacciResult()));
        await server.StartAsync();
        await server.StopAsync();

        var refused = Assert.Throws<ObjectDisposedException>(server.Start);
        Assert.Contains("was stopped; create a new one", refused.Message, StringComparison.Ordinal);
        await Assert.ThrowsAsync<ObjectDisposedException>(() => server.StartAsync());
    }

    [Fact]
    public async Task Queued_goals_run_one_at_a_time_in_the_order_they_arrived()
    {
        await using var session = await BridgeSession.StartAsync();
        await using Gated gated = await Gated.StartAsync(session, GoalPolicy.Queued);

        GoalHandle<FibonacciFeedback, FibonacciResult> first = await gated.Client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Poll.UntilAsync(() => gated.Steps.Contains("start 1"), "the first goal starts");
        GoalHandle<FibonacciFeedback, FibonacciResult> second = await gated.Client.SendGoalAsync(new FibonacciGoal { order = 2 });
        GoalHandle<FibonacciFeedback, FibonacciResult> third = await gated.Client.SendGoalAsync(new FibonacciGoal { order = 3 });
        await Poll.UntilAsync(() => gated.Server.ActiveGoals == 3, "all three goals reach the server");
        Assert.Equal(new[] { "start 1" }, gated.Steps.ToArray());

        gated.Release.SetResult(true);
        GoalResult<FibonacciResult>[] results = await Task.WhenAll(first.GetResultAsync(Limit), second.GetResultAsync(Limit), third.GetResultAsync(Limit));

        Assert.All(results, r => Assert.Equal(ActionStatus.STATUS_SUCCEEDED, r.Status));
        Assert.Equal(new[] { "start 1", "end 1", "start 2", "end 2", "start 3", "end 3" }, gated.Steps.ToArray());
        Assert.Equal(GoalPolicy.Queued, gated.Server.Options.Policy);
    }

    [Fact]
    public async Task Concurrent_goals_run_side_by_side()
    {
        await using var session = await BridgeSession.StartAsync();
        await using Gated gated = await Gated.StartAsync(session, GoalPolicy.Concurrent);

        GoalHandle<FibonacciFeedback, FibonacciResult> first = await gated.Client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Poll.UntilAsync(() => gated.Steps.Contains("start 1"), "the first goal starts");
        GoalHandle<FibonacciFeedback, FibonacciResult> second = await gated.Client.SendGoalAsync(new FibonacciGoal { order = 2 });

        // The second goal ends while the first is still held.
        Assert.Equal(ActionStatus.STATUS_SUCCEEDED, (await second.GetResultAsync(Limit)).Status);
        Assert.False(first.Result.IsCompleted);
        gated.Release.SetResult(true);
        Assert.Equal(ActionStatus.STATUS_SUCCEEDED, (await first.GetResultAsync(Limit)).Status);
        Assert.Equal(new[] { "start 1", "start 2", "end 2", "end 1" }, gated.Steps.ToArray());
    }

    [Fact]
    public async Task A_queued_goal_canceled_while_it_waits_ends_canceled_at_once_without_reaching_the_handler()
    {
        await using var session = await BridgeSession.StartAsync();
        await using Gated gated = await Gated.StartAsync(session, GoalPolicy.Queued);

        GoalHandle<FibonacciFeedback, FibonacciResult> first = await gated.Client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Poll.UntilAsync(() => gated.Steps.Contains("start 1"), "the first goal starts");
        GoalHandle<FibonacciFeedback, FibonacciResult> waiting = await gated.Client.SendGoalAsync(new FibonacciGoal { order = 2 });
        await Poll.UntilAsync(() => gated.Server.ActiveGoals == 2, "the second goal reaches the server");
        await waiting.CancelAsync();

        // It ends while the first goal still runs: nothing waits for its turn.
        GoalResult<FibonacciResult> canceled = await waiting.GetResultAsync(Limit);
        Assert.Equal(ActionStatus.STATUS_CANCELED, canceled.Status);
        Assert.False(first.Result.IsCompleted);

        gated.Release.SetResult(true);
        Assert.Equal(ActionStatus.STATUS_SUCCEEDED, (await first.GetResultAsync(Limit)).Status);
        Assert.Equal(new[] { "start 1", "end 1" }, gated.Steps.ToArray());
    }

    [Fact]
    public async Task A_hand_driven_server_hands_each_goal_over_and_reports_each_cancel_with_the_status_it_led_to()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("hand_driven");
        var handedOver = new ConcurrentQueue<GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>>();
        var cancels = new ConcurrentQueue<ActionStatus>();
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            await session.ConnectAsync(),
            name,
            goal =>
            {
                handedOver.Enqueue(goal);
                goal.SetExecuting();
            },
            (goal, reached) =>
            {
                cancels.Enqueue(reached);
                goal.SetCanceled(new FibonacciResult { sequence = new[] { 7 } });
            },
            new ActionServerOptions { Policy = GoalPolicy.Queued });
        await server.StartAsync();
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);

        GoalHandle<FibonacciFeedback, FibonacciResult> goal = await client.SendGoalAsync(new FibonacciGoal { order = 4 });
        await Poll.UntilAsync(() => handedOver.TryPeek(out var g) && g.Status == ActionStatus.STATUS_EXECUTING, "the goal is handed over and executing");
        await goal.CancelAsync();
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_CANCELED, result.Status);
        Assert.Equal(new[] { 7 }, result.Result!.sequence);
        Assert.Equal(new[] { ActionStatus.STATUS_CANCELING }, cancels.ToArray());
        Assert.Equal(4, handedOver.Single().Goal.order);
    }

    [Fact]
    public async Task An_unknown_policy_is_refused_when_the_server_is_made()
    {
        await using var session = await BridgeSession.StartAsync(rosapi: false);
        RosSocket socket = await session.ConnectAsync();

        ArgumentException refused = Assert.Throws<ArgumentException>(() => new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            socket, BridgeSession.UniqueName("unknown_policy"), _ => Task.FromResult(new FibonacciResult()), new ActionServerOptions { Policy = (GoalPolicy)7 }));
        Assert.Contains("7", refused.Message, StringComparison.Ordinal);
    }

    /// <summary>A server whose goal of order 1 is held until <see cref="Release"/>; every goal notes its start and end in <see cref="Steps"/>.</summary>
    private sealed class Gated : IAsyncDisposable
    {
        private Gated(ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult> server, ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client, ConcurrentQueue<string> steps, TaskCompletionSource<bool> release)
        {
            Server = server;
            Client = client;
            Steps = steps;
            Release = release;
        }

        public ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult> Server { get; }

        public ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> Client { get; }

        public ConcurrentQueue<string> Steps { get; }

        public TaskCompletionSource<bool> Release { get; }

        public static async Task<Gated> StartAsync(BridgeSession session, GoalPolicy policy)
        {
            string name = BridgeSession.UniqueName("policy");
            var steps = new ConcurrentQueue<string>();
            var release = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
            var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
                await session.ConnectAsync(),
                name,
                async goal =>
                {
                    steps.Enqueue($"start {goal.Goal.order}");
                    if (goal.Goal.order == 1)
                    {
                        await release.Task.ConfigureAwait(false);
                    }

                    steps.Enqueue($"end {goal.Goal.order}");
                    return new FibonacciResult { sequence = new[] { goal.Goal.order } };
                },
                new ActionServerOptions { Policy = policy });
            await server.StartAsync();
            var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(await session.ConnectAsync(), name);
            return new Gated(server, client, steps, release);
        }

        public async ValueTask DisposeAsync()
        {
            Release.TrySetResult(true);
            await Client.DisposeAsync();
            await Server.DisposeAsync();
        }
    }
}

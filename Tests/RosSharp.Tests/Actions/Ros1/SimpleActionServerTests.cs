namespace RosSharp.Tests.Actions.Ros1;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.Tests.Support.Ros1;
using Xunit;
using Client = RosSharp.RosBridgeClient.Actions.Ros1.ActionClient<
    RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciGoal,
    RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciFeedback,
    RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciResult>;
using Context = RosSharp.RosBridgeClient.Actions.Ros1.GoalContext<
    RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciGoal,
    RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciFeedback,
    RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciResult>;
using Server = RosSharp.RosBridgeClient.Actions.Ros1.ActionServer<
    RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciGoal,
    RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciFeedback,
    RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciResult>;

public class SimpleActionServerTests : IClassFixture<RelayFixture>
{
    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);
    private readonly RelayFixture fixture;

    public SimpleActionServerTests(RelayFixture fixture)
    {
        this.fixture = fixture;
    }

    [Fact]
    public async Task A_newer_goal_preempts_the_active_one_which_ends_preempted()
    {
        var runs = new ConcurrentQueue<int>();
        (Client client, _) = await StartAsync(goal =>
        {
            runs.Enqueue(goal.Goal.order);
            return goal.Goal.order == 1 ? ActionServerTests.WaitForCancelAsync(goal) : Task.FromResult(ActionServerTests.Result(2));
        });

        var first = await client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Eventually.TrueAsync(() => runs.Contains(1), "the first goal runs");
        var second = await client.SendGoalAsync(new FibonacciGoal { order = 2 });
        GoalResult<FibonacciResult> preempted = await first.GetResultAsync(Bound);
        GoalResult<FibonacciResult> succeeded = await second.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.PREEMPTED, preempted.Status);
        Assert.Equal(new[] { 1 }, preempted.Result!.sequence);
        Assert.Equal(ActionStatus.SUCCEEDED, succeeded.Status);
        Assert.Equal(new[] { 1, 2 }, runs);
    }

    [Fact]
    public async Task A_newer_goal_replaces_a_waiting_one_which_ends_recalled_without_running()
    {
        var runs = new ConcurrentQueue<int>();
        var releaseFirst = new TaskCompletionSource();
        (Client client, string name) = await StartAsync(async goal =>
        {
            runs.Enqueue(goal.Goal.order);
            if (goal.Goal.order == 1)
            {
                // Slow to notice the preemption, so the next goal has to wait.
                await releaseFirst.Task.WaitAsync(Bound);
            }

            return ActionServerTests.Result(goal.Goal.order);
        });
        ActionlibPeer observer = await ActionlibPeer.ConnectAsync(fixture, name);

        var first = await client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Eventually.TrueAsync(() => runs.Contains(1), "the first goal runs");
        var waiting = client.SendGoal(new FibonacciGoal { order = 2 });
        await observer.WaitForStatusAsync(waiting.GoalId, GoalStatus.PENDING);
        var newest = client.SendGoal(new FibonacciGoal { order = 3 });
        GoalResult<FibonacciResult> recalled = await waiting.GetResultAsync(Bound);
        releaseFirst.SetResult();

        Assert.Equal(ActionStatus.RECALLED, recalled.Status);
        Assert.Contains("replaced by a newer goal", recalled.Text, StringComparison.Ordinal);
        Assert.Equal(ActionStatus.PREEMPTED, (await first.GetResultAsync(Bound)).Status);
        Assert.Equal(ActionStatus.SUCCEEDED, (await newest.GetResultAsync(Bound)).Status);
        Assert.Equal(new[] { 1, 3 }, runs);
    }

    [Fact]
    public async Task A_waiting_goal_canceled_before_its_handler_starts_ends_recalled()
    {
        var runs = new ConcurrentQueue<int>();
        var releaseFirst = new TaskCompletionSource();
        (Client client, string name) = await StartAsync(async goal =>
        {
            runs.Enqueue(goal.Goal.order);
            await releaseFirst.Task.WaitAsync(Bound);
            return ActionServerTests.Result(goal.Goal.order);
        });
        ActionlibPeer observer = await ActionlibPeer.ConnectAsync(fixture, name);

        var first = await client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Eventually.TrueAsync(() => runs.Contains(1), "the first goal runs");
        var waiting = client.SendGoal(new FibonacciGoal { order = 2 });
        await observer.WaitForStatusAsync(waiting.GoalId, GoalStatus.PENDING);
        await waiting.CancelAsync();
        GoalResult<FibonacciResult> recalled = await waiting.GetResultAsync(Bound);
        releaseFirst.SetResult();
        await first.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.RECALLED, recalled.Status);
        Assert.Equal("canceled before it started", recalled.Text);
        Assert.Equal(new[] { 1 }, runs);
    }

    [Fact]
    public async Task A_goal_stamped_before_the_current_one_is_recalled_at_once()
    {
        (_, string name) = await StartAsync(ActionServerTests.WaitForCancelAsync);
        ActionlibPeer peer = await ActionlibPeer.ConnectAsync(fixture, name);
        await peer.WaitForServerAsync();
        DateTime t = DateTime.UtcNow;

        peer.SendGoal("current", ActionlibPeer.Stamp(t), 1);
        await peer.WaitForStatusAsync("current", GoalStatus.ACTIVE);
        peer.SendGoal("older", ActionlibPeer.Stamp(t.AddSeconds(-5)), 2);
        var recalled = await peer.WaitForResultAsync("older");

        Assert.Equal(GoalStatus.RECALLED, recalled.status.status);
        Assert.Equal(GoalStatus.ACTIVE, peer.LatestStatusOf("current")!.status);
        peer.Cancel("current", ActionlibPeer.Stamp(DateTime.UnixEpoch));
        Assert.Equal(GoalStatus.PREEMPTED, (await peer.WaitForResultAsync("current")).status.status);
    }

    private async Task<(Client Client, string Name)> StartAsync(Func<Context, Task<FibonacciResult>> execute)
    {
        string name = RelayFixture.UniqueActionName("simple");
        var server = new Server(await fixture.ConnectAsync(), name, execute, ActionServerOptions.Default with { Policy = GoalPolicy.Simple });
        server.Start();
        var client = new Client(await fixture.ConnectAsync(), name);
        Assert.True(await client.WaitForServerAsync(Bound), "the client hears the server");
        return (client, name);
    }
}

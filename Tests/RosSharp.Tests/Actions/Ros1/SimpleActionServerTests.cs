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
using RosSharp.RosBridgeClient.Actionlib;
using static RosSharp.Tests.Support.Ros1.FibonacciActions;

[TestKind(Kind.Integration)]
public class SimpleActionServerTests(RelayFixture fixture) : IClassFixture<RelayFixture>
{
    [Fact]
    public async Task A_newer_goal_preempts_the_active_one_which_ends_preempted()
    {
        var runs = new ConcurrentQueue<int>();
        var (client, _) = await StartAsync(goal =>
        {
            runs.Enqueue(goal.Goal.order);
            return goal.Goal.order == 1 ? WaitForCancelAsync(goal) : Task.FromResult(Result(2));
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
        WaitingGoal setup = await WithAWaitingGoalAsync();

        var newest = setup.Client.SendGoal(new FibonacciGoal { order = 3 });
        GoalResult<FibonacciResult> recalled = await setup.Waiting.GetResultAsync(Bound);
        setup.ReleaseFirst.SetResult();

        Assert.Equal(ActionStatus.RECALLED, recalled.Status);
        Assert.Contains("replaced by a newer goal", recalled.StatusText, StringComparison.Ordinal);
        Assert.Equal(ActionStatus.PREEMPTED, (await setup.First.GetResultAsync(Bound)).Status);
        Assert.Equal(ActionStatus.SUCCEEDED, (await newest.GetResultAsync(Bound)).Status);
        Assert.Equal(new[] { 1, 3 }, setup.Runs);
    }

    [Fact]
    public async Task A_waiting_goal_canceled_before_its_handler_starts_ends_recalled()
    {
        WaitingGoal setup = await WithAWaitingGoalAsync();

        await setup.Waiting.CancelAsync();
        GoalResult<FibonacciResult> recalled = await setup.Waiting.GetResultAsync(Bound);
        setup.ReleaseFirst.SetResult();
        await setup.First.GetResultAsync(Bound);

        Assert.Equal(ActionStatus.RECALLED, recalled.Status);
        Assert.Equal("canceled before it started", recalled.StatusText);
        Assert.Equal(new[] { 1 }, setup.Runs);
    }

    [Fact]
    public async Task A_goal_stamped_before_the_current_one_is_recalled_at_once()
    {
        (_, string name) = await StartAsync(WaitForCancelAsync);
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

    /// <summary>
    /// A first goal (order 1) that is slow to notice its preemption — it ends only when released —
    /// and a second (order 2) that therefore waits its turn, listed pending.
    /// </summary>
    private async Task<WaitingGoal> WithAWaitingGoalAsync()
    {
        var runs = new ConcurrentQueue<int>();
        var releaseFirst = new TaskCompletionSource();
        var (client, name) = await StartAsync(async goal =>
        {
            runs.Enqueue(goal.Goal.order);
            if (goal.Goal.order == 1)
            {
                await releaseFirst.Task.WaitAsync(Bound);
            }

            return Result(goal.Goal.order);
        });
        ActionlibPeer observer = await ActionlibPeer.ConnectAsync(fixture, name);
        var first = await client.SendGoalAsync(new FibonacciGoal { order = 1 });
        await Eventually.TrueAsync(() => runs.Contains(1), "the first goal runs");
        var waiting = client.SendGoal(new FibonacciGoal { order = 2 });
        await observer.WaitForStatusAsync(waiting.GoalId, GoalStatus.PENDING);
        return new WaitingGoal(client, first, waiting, runs, releaseFirst);
    }

    private async Task<(ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> Client, string Name)> StartAsync(
        Func<GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>, Task<FibonacciResult>> execute)
    {
        var (_, client, name) = await fixture.StartAsync("simple", execute, ActionServerOptions.Default with { Policy = GoalPolicy.Simple });
        return (client, name);
    }

    private sealed record WaitingGoal(
        ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> Client,
        GoalHandle<FibonacciFeedback, FibonacciResult> First,
        GoalHandle<FibonacciFeedback, FibonacciResult> Waiting,
        ConcurrentQueue<int> Runs,
        TaskCompletionSource ReleaseFirst);
}

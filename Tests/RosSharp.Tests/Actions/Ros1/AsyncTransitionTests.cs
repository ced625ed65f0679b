namespace RosSharp.Tests.Actions.Ros1;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.Tests.Support.Ros1;
using Xunit;
using RosSharp.RosBridgeClient.Actionlib;
using static RosSharp.Tests.Support.Ros1.FibonacciActions;

// The awaitable transitions hold no thread while the server's owner loop decides: called while
// the loop is held, they return at once on the caller's thread, and complete once it decides.
// That does not depend on how many threads the pool has (the test process raises its floor).
[TestKind(Kind.Integration)]
public class AsyncTransitionTests(RelayFixture fixture) : IClassFixture<RelayFixture>
{
    private const int Goals = 16;

    [Fact]
    public async Task Transitions_of_many_goals_called_from_one_thread_while_the_loop_is_held_return_at_once_and_complete_once_it_decides()
    {
        var contexts = new ConcurrentQueue<GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>>();
        var allRunning = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        var finish = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        var (server, client, _) = await fixture.StartAsync("async_transitions", async goal =>
        {
            contexts.Enqueue(goal);
            if (contexts.Count == Goals)
            {
                allRunning.TrySetResult();
            }

            await finish.Task.WaitAsync(Bound * 3);
            return Result(goal.Goal.order);
        });
        await using var owned = server;

        var handles = await Task.WhenAll(Enumerable.Range(0, Goals).Select(n => client.SendGoalAsync(new FibonacciGoal { order = n })));
        await allRunning.Task.WaitAsync(Bound);

        using var gate = new ManualResetEventSlim();
        HoldLoop(server, gate);
        try
        {
            // One thread issues every goal's transition, half of them through the neutral
            // interface: a transition that waited for the held loop would keep it at the first.
            Task<bool>[] decisions = await OnOneThreadAsync(() => contexts
                .Select((goal, i) => i % 2 == 0
                    ? goal.SetSucceededAsync(Result(-1), "done")
                    : ((IGoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>)goal).SetAbortedAsync(Result(-2), "stopped", CancellationToken.None))
                .ToArray());

            Assert.Equal(Goals, decisions.Length);
            Assert.All(decisions, d => Assert.False(d.IsCompleted)); // the loop is held: nothing decided yet

            gate.Set();
            Assert.All(await Task.WhenAll(decisions).WaitAsync(Bound), Assert.True);
        }
        finally
        {
            gate.Set();
            finish.TrySetResult();
        }

        var statuses = await Task.WhenAll(handles.Select(h => h.GetResultAsync(Bound)));
        Assert.Equal(Goals / 2, statuses.Count(r => r.Status == ActionStatus.SUCCEEDED && r.Result!.sequence.SequenceEqual(new[] { -1 })));
        Assert.Equal(Goals / 2, statuses.Count(r => r.Status == ActionStatus.ABORTED && r.Result!.sequence.SequenceEqual(new[] { -2 })));
    }

    [Fact]
    public async Task A_canceled_token_ends_the_wait_not_the_transition_and_a_stopped_server_refuses_at_once()
    {
        var running = new TaskCompletionSource<GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);
        var (server, client, _) = await fixture.StartAsync("async_transition_token", async goal =>
        {
            running.TrySetResult(goal);
            return await WaitForCancelAsync(goal);
        });
        await using var owned = server;
        var handle = await client.SendGoalAsync(new FibonacciGoal { order = 3 });
        GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult> context = await running.Task.WaitAsync(Bound);

        using var gate = new ManualResetEventSlim();
        using var waitNoLonger = new CancellationTokenSource();
        HoldLoop(server, gate);
        Task<bool> succeeding;
        try
        {
            succeeding = context.SetSucceededAsync(Result(7), "", waitNoLonger.Token);
            Assert.False(succeeding.IsCompleted);
            waitNoLonger.Cancel();
            await Assert.ThrowsAnyAsync<OperationCanceledException>(() => succeeding.WaitAsync(Bound));
        }
        finally
        {
            gate.Set();
        }

        // The server still decided the transition it was handed.
        var result = await handle.GetResultAsync(Bound);
        Assert.Equal(ActionStatus.SUCCEEDED, result.Status);
        Assert.Equal(new[] { 7 }, result.Result!.sequence);

        await server.StopAsync().WaitAsync(Bound);
        Task<bool> afterStop = context.SetAbortedAsync(Result(8), "too late");
        Assert.True(afterStop.IsCompleted, "a stopped server answers at once");
        Assert.False(await afterStop);
        Assert.False(context.SetAborted(Result(8), "too late"));
    }

    // Holds the server's owner loop until the gate opens: the loop's thread waits in an event of
    // its own, so everything posted meanwhile waits behind it.
    private static void HoldLoop(ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult> server, ManualResetEventSlim gate)
    {
        var held = new ManualResetEventSlim();
        Assert.True(((IServerStatusHost<ActionStatus, GoalEvent>)server.Engine).Post(() =>
        {
            held.Set();
            gate.Wait(Bound * 3);
        }));
        Assert.True(held.Wait(Bound), "the loop is held");
        held.Dispose();
    }

    // Runs work on a thread of its own and gives its value once that thread is done with it.
    private static async Task<T> OnOneThreadAsync<T>(Func<T> work)
    {
        var done = new TaskCompletionSource<T>(TaskCreationOptions.RunContinuationsAsynchronously);
        var thread = new Thread(() =>
        {
            try
            {
                done.TrySetResult(work());
            }
#pragma warning disable CA1031 // Handed to the test as its failure.
            catch (Exception e)
#pragma warning restore CA1031
            {
                done.TrySetException(e);
            }
        })
        { IsBackground = true };
        thread.Start();
        return await done.Task.WaitAsync(Bound);
    }
}

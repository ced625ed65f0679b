namespace RosSharp.Tests.Support.Ros1;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using Xunit;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>The modern ROS 1 client and server for the Fibonacci messages, and what their tests share.</summary>
internal static class FibonacciActions
{
    /// <summary>How long any single wait in a test may take.</summary>
    public static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);

    public static ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> Client(RosSocket socket, string name, TimeSpan? serverTimeout = null) =>
        new(socket, name) { ServerTimeout = serverTimeout ?? TimeSpan.FromSeconds(1) };

    public static ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult> Server(
        RosSocket socket,
        string name,
        Func<GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>, Task<FibonacciResult>> execute,
        ActionServerOptions? options = null,
        Func<FibonacciGoal, string?>? validate = null)
    {
        var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, name, execute, options, validate);
        server.Start();
        return server;
    }

    /// <summary>A started server on its own socket, and a client on another that has heard it.</summary>
    public static async Task<(ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult> Server, ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> Client, string Name)> StartAsync(
        this RelayFixture fixture,
        string what,
        Func<GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>, Task<FibonacciResult>> execute,
        ActionServerOptions? options = null,
        Func<FibonacciGoal, string?>? validate = null)
    {
        string name = RelayFixture.UniqueActionName(what);
        var server = Server(await fixture.ConnectAsync(), name, execute, options, validate);
        var client = Client(await fixture.ConnectAsync(), name);
        Assert.True(await client.WaitForServerAsync(Bound), "the client hears the server");
        return (server, client, name);
    }

    public static FibonacciFeedback Feedback(params int[] sequence) => new() { sequence = sequence };

    public static FibonacciResult Result(params int[] sequence) => new() { sequence = sequence };

    /// <summary>An execute delegate that runs until canceled (within bounds) and returns the goal's order as its partial result.</summary>
    public static async Task<FibonacciResult> WaitForCancelAsync(GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult> goal)
    {
        try
        {
            await Task.Delay(Bound * 3, goal.CancellationToken);
        }
        catch (OperationCanceledException)
        {
            // Canceled, as the test meant.
        }

        return Result(goal.Goal.order);
    }

    /// <summary>
    /// Sends a long goal, cancels it after its third feedback and checks that it ended PREEMPTED
    /// with a correct partial sequence, as actionlib's SimpleActionServer and ours both end it.
    /// </summary>
    public static async Task CancelAfterThirdFeedbackEndsPreemptedAsync(ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client, TimeSpan limit)
    {
        var thirdFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        int seen = 0;
        GoalHandle<FibonacciFeedback, FibonacciResult> goal = client.SendGoal(
            new FibonacciGoal { order = 40 },
            _ =>
            {
                if (System.Threading.Interlocked.Increment(ref seen) == 3)
                {
                    thirdFeedback.TrySetResult(true);
                }
            });
        await thirdFeedback.Task.WaitAsync(limit);
        await goal.CancelAsync();
        GoalResult<FibonacciResult> result = await goal.GetResultAsync(limit);

        Assert.Equal(RosSharp.RosBridgeClient.Actionlib.ActionStatus.PREEMPTED, result.Status);
        int[] partial = result.Result!.sequence;
        Assert.InRange(partial.Length, 4, 40);
        Assert.Equal(RosSharp.Samples.Fibonacci.FibonacciSequence.Of(partial.Length - 1), partial);
    }
}

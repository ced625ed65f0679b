namespace RosSharp.Tests.Actions.Neutral;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.Samples.Fibonacci;
using RosSharp.Samples.Fibonacci.Ros1;
using RosSharp.Samples.Fibonacci.Ros2;
using RosSharp.Tests.EndToEnd;
using Xunit;

/// <summary>
/// Code written once against the core's interfaces (<see cref="IActionClient{TGoal, TFeedback, TResult}"/>,
/// <see cref="IGoalHandle{TFeedback, TResult}"/>, <see cref="IGoalResult{TResult}"/>, <see cref="IActionServer"/>,
/// <see cref="IGoalContext{TGoal, TFeedback, TResult}"/>) runs against a ROS 1 and a ROS 2 client and
/// server through the embedded bridge, and reads the same ends in the same words.
/// </summary>
[TestKind(Kind.Integration)]
public class NeutralFaceTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task One_helper_written_against_the_interfaces_gets_the_same_Fibonacci_result_from_a_ROS_1_and_a_ROS_2_client()
    {
        await using var session = await BridgeSession.StartAsync();

        Run ros1 = await SucceedAsync(session, 1);
        Run ros2 = await SucceedAsync(session, 2);

        foreach (Run run in new[] { ros1, ros2 })
        {
            Assert.Equal(GoalOutcome.Succeeded, run.Outcome);
            Assert.Equal(GoalState.Succeeded, run.State);
            Assert.True(run.Succeeded);
            Assert.Null(run.Error);
            Assert.Equal(new[] { 0, 1, 1, 2, 3, 5 }, run.Sequence);
            Assert.Equal(new[] { 2, 3, 4, 5, 6 }, run.FeedbackLengths);
        }

        Assert.Equal(ros1 with { DialectStatus = "" }, ros2 with { DialectStatus = "" });

        // Each dialect's own status stays its own.
        Assert.Equal("SUCCEEDED", ros1.DialectStatus);
        Assert.Equal("STATUS_SUCCEEDED", ros2.DialectStatus);
    }

    [Theory]
    [InlineData(1)]
    [InlineData(2)]
    public async Task A_cancel_through_the_interface_ends_the_goal_canceled_with_the_partial_sequence(int ros)
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await StartServerAsync(session, ros, name, TimeSpan.FromMilliseconds(50));
        RosSocket socket = await session.ConnectAsync();

        Run run = ros == 1
            ? await CancelAfterFirstFeedbackAsync(session.Own(Ros1Fibonacci.CreateClient(socket, name)), Ros1Fibonacci.Messages)
            : await CancelAfterFirstFeedbackAsync(session.Own(Ros2Fibonacci.CreateClient(socket, name)), Ros2Fibonacci.Messages);

        Assert.Equal(GoalOutcome.Canceled, run.Outcome);
        Assert.Equal(GoalState.Canceled, run.State);
        Assert.False(run.Succeeded);
        Assert.InRange(run.Sequence.Length, 2, 40);
        Assert.Equal(new[] { 0, 1 }, run.Sequence.Take(2));
    }

    [Theory]
    [InlineData(1, GoalOutcome.Rejected)]
    [InlineData(2, GoalOutcome.Aborted)]
    public async Task A_goal_the_server_refuses_ends_as_each_dialect_reports_a_refusal(int ros, GoalOutcome expected)
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await StartServerAsync(session, ros, name, TimeSpan.Zero);
        RosSocket socket = await session.ConnectAsync();

        Run run = ros == 1
            ? await SendAsync(session.Own(Ros1Fibonacci.CreateClient(socket, name)), Ros1Fibonacci.Messages, 0)
            : await SendAsync(session.Own(Ros2Fibonacci.CreateClient(socket, name)), Ros2Fibonacci.Messages, 0);

        Assert.Equal(expected, run.Outcome);
        Assert.Equal((GoalState)expected, run.State);
        Assert.False(run.Succeeded);
        Assert.Empty(run.FeedbackLengths);
    }

    [Theory]
    [InlineData(1)]
    [InlineData(2)]
    public async Task The_handle_gives_one_result_task_through_the_interface_ending_with_the_dialects_own_result(int ros)
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await StartServerAsync(session, ros, name, TimeSpan.Zero);
        RosSocket socket = await session.ConnectAsync();

        if (ros == 1)
        {
            var client = session.Own(new RosSharp.RosBridgeClient.Actions.Ros1.ActionClient<
                RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciGoal,
                RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciFeedback,
                RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials.FibonacciResult>(socket, name));
            var handle = await client.SendGoalAsync(Ros1Fibonacci.Messages.Goal(3));
            await AssertOneResultAsync(handle, handle.Result);
        }
        else
        {
            var client = session.Own(new ros2::RosSharp.RosBridgeClient.Actions.Ros2.ActionClient<
                ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces.FibonacciGoal,
                ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces.FibonacciFeedback,
                ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces.FibonacciResult>(socket, name));
            var handle = await client.SendGoalAsync(Ros2Fibonacci.Messages.Goal(3));
            await AssertOneResultAsync(handle, handle.Result);
        }
    }

    private static async Task AssertOneResultAsync<TFeedback, TResult, TConcrete>(IGoalHandle<TFeedback, TResult> handle, Task<TConcrete> concrete)
        where TResult : class
        where TConcrete : class, IGoalResult<TResult>
    {
        Task<IGoalResult<TResult>> first = handle.Result;
        Assert.Same(first, handle.Result);
        IGoalResult<TResult> neutral = await first.WaitAsync(Limit);
        Assert.Same(await concrete, neutral);
        Assert.Same(neutral, await handle.GetResultAsync(Limit));
        Assert.Equal(GoalOutcome.Succeeded, neutral.Outcome);
        Assert.Equal(GoalState.Succeeded, handle.State);
    }

    private static async Task<Run> SucceedAsync(BridgeSession session, int ros)
    {
        string name = BridgeSession.UniqueName("fibonacci");
        await StartServerAsync(session, ros, name, TimeSpan.Zero);
        RosSocket socket = await session.ConnectAsync();
        return ros == 1
            ? await SendAsync(session.Own(Ros1Fibonacci.CreateClient(socket, name)), Ros1Fibonacci.Messages, 5)
            : await SendAsync(session.Own(Ros2Fibonacci.CreateClient(socket, name)), Ros2Fibonacci.Messages, 5);
    }

    /// <summary>Either dialect's server behind <see cref="IActionServer"/>, running the one piece of Fibonacci work written against <see cref="IGoalContext{TGoal, TFeedback, TResult}"/>.</summary>
    private static async Task StartServerAsync(BridgeSession session, int ros, string name, TimeSpan step)
    {
        RosSocket socket = await session.ConnectAsync();
        IActionServer server = session.Own(ros == 1
            ? Ros1Fibonacci.CreateServer(socket, name, step, _ => { })
            : Ros2Fibonacci.CreateServer(socket, name, step, _ => { }));
        server.Start();
        Assert.Equal(name, server.ActionName);

        // A goal from another connection must not overtake the advertisement through the bridge.
        await socket.PingAsync();
    }

    /// <summary>The helper under test: nothing in it knows which dialect it drives.</summary>
    private static async Task<Run> SendAsync<TGoal, TFeedback, TResult>(IActionClient<TGoal, TFeedback, TResult> client, FibonacciMessages<TGoal, TFeedback, TResult> messages, int order)
        where TResult : class
    {
        Assert.True(await client.WaitForServerAsync(Limit));
        IGoalHandle<TFeedback, TResult> goal = await client.SendGoalAsync(messages.Goal(order));
        List<int> lengths = await ReadFeedbackAsync(goal, messages, _ => { });
        return await EndAsync(client, goal, messages, lengths);
    }

    private static async Task<Run> CancelAfterFirstFeedbackAsync<TGoal, TFeedback, TResult>(IActionClient<TGoal, TFeedback, TResult> client, FibonacciMessages<TGoal, TFeedback, TResult> messages)
        where TResult : class
    {
        Assert.True(await client.WaitForServerAsync(Limit));
        IGoalHandle<TFeedback, TResult> goal = await client.SendGoalAsync(messages.Goal(40));
        Task? cancel = null;
        List<int> lengths = await ReadFeedbackAsync(goal, messages, _ => cancel ??= goal.CancelAsync());
        Assert.NotNull(cancel);
        await cancel!.WaitAsync(Limit);
        return await EndAsync(client, goal, messages, lengths);
    }

    private static async Task<List<int>> ReadFeedbackAsync<TGoal, TFeedback, TResult>(IGoalHandle<TFeedback, TResult> goal, FibonacciMessages<TGoal, TFeedback, TResult> messages, Action<TFeedback> seen)
        where TResult : class
    {
        using var limit = new CancellationTokenSource(Limit);
        var lengths = new List<int>();
        await foreach (TFeedback feedback in goal.ReadFeedbackAsync(limit.Token))
        {
            lengths.Add(messages.FeedbackSequence(feedback).Length);
            seen(feedback);
        }

        return lengths;
    }

    private static async Task<Run> EndAsync<TGoal, TFeedback, TResult>(IActionClient<TGoal, TFeedback, TResult> client, IGoalHandle<TFeedback, TResult> goal, FibonacciMessages<TGoal, TFeedback, TResult> messages, List<int> lengths)
        where TResult : class
    {
        IGoalResult<TResult> result = await goal.GetResultAsync(Limit);
        Assert.Equal(0, client.ActiveGoals);
        return new Run(
            result.Outcome,
            goal.State,
            result.Succeeded,
            result.Error,
            result.Result is { } message ? messages.ResultSequence(message) : Array.Empty<int>(),
            lengths.ToArray(),
            result.DialectStatus.ToString());
    }

    /// <summary>What the helper saw of one goal, in the dialect-neutral words (and the dialect's own status name).</summary>
    private sealed record Run(GoalOutcome Outcome, GoalState State, bool Succeeded, string? Error, int[] Sequence, int[] FeedbackLengths, string DialectStatus)
    {
        // Arrays compare by their items, so two runs that saw the same compare equal.
        public bool Equals(Run? other) =>
            other is not null && Outcome == other.Outcome && State == other.State && Succeeded == other.Succeeded && Error == other.Error
            && Sequence.SequenceEqual(other.Sequence) && FeedbackLengths.SequenceEqual(other.FeedbackLengths) && DialectStatus == other.DialectStatus;

        public override int GetHashCode() => HashCode.Combine(Outcome, State, Sequence.Length, DialectStatus);
    }
}

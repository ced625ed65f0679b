namespace RosSharp.Tests.Actions.Ros2;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Action;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.Tests.EndToEnd;
using RosSharp.Tests.Support;
using Xunit;

// The ROS 2 reference (ROS#) client over the public async API: its status is the goal handle's,
// and only the latest goal's handle updates the shared fields.
[TestKind(Kind.Integration)]
public class ReferenceClientTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task A_replaced_goal_that_ends_later_changes_none_of_the_shared_fields()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("replaced");
        var release = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            await session.ConnectAsync(),
            name,
            async goal =>
            {
                if (goal.Goal.order == 1)
                {
                    await release.Task.ConfigureAwait(false);
                }

                goal.PublishFeedback(new FibonacciFeedback { partial_sequence = new[] { goal.Goal.order } });
                return new FibonacciResult { sequence = new[] { goal.Goal.order, goal.Goal.order } };
            });
        await server.StartAsync();
        var client = new RecordingClient(name, await session.ConnectAsync());

        client.Send(1);
        Task<GoalResult<FibonacciResult>> first = client.Result!;
        await Poll.UntilAsync(() => server.ActiveGoals == 1, "the first goal reaches the server");
        client.Send(2);
        await client.Result!.WaitAsync(Limit);
        await Poll.UntilAsync(() => client.Results == 1, "the second goal's result hook runs");

        release.SetResult(true);
        GoalResult<FibonacciResult> firstEnd = await first.WaitAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_SUCCEEDED, firstEnd.Status);
        Assert.Equal(new[] { 1, 1 }, firstEnd.Result!.sequence);
        Assert.Equal(new[] { 2, 2 }, client.Shared.action_result.values.sequence);
        Assert.Equal(new[] { 2 }, client.Shared.action_feedback.values.partial_sequence);
        Assert.Equal((sbyte)ActionStatus.STATUS_SUCCEEDED, client.goalStatus.status);
        Assert.Equal(1, client.Results);
        Assert.Equal(1, client.Feedbacks);
    }

    [Fact]
    public async Task The_status_is_the_handles_executing_from_the_first_feedback_and_canceling_once_a_cancel_was_sent()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("status");
        var canceled = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            await session.ConnectAsync(),
            name,
            async goal =>
            {
                goal.PublishFeedback(new FibonacciFeedback { partial_sequence = new[] { 0 } });
                using (goal.CancellationToken.Register(() => canceled.TrySetResult(true)))
                {
                    await canceled.Task.ConfigureAwait(false);
                }

                return new FibonacciResult { sequence = new[] { 0 } };
            });
        await server.StartAsync();
        var client = new RecordingClient(name, await session.ConnectAsync());

        client.Send(3);
        await Poll.UntilAsync(() => client.Feedbacks == 1, "the first feedback arrives");
        Assert.Equal((sbyte)ActionStatus.STATUS_EXECUTING, client.goalStatus.status);

        client.CancelGoal();
        Assert.Equal((sbyte)ActionStatus.STATUS_CANCELING, client.goalStatus.status);
        GoalResult<FibonacciResult> end = await client.Result!.WaitAsync(Limit);
        await Poll.UntilAsync(() => client.Results == 1, "the result hook runs");

        Assert.Equal(ActionStatus.STATUS_CANCELED, end.Status);
        Assert.Equal((sbyte)ActionStatus.STATUS_CANCELED, client.goalStatus.status);
        Assert.Equal(
            new[] { ActionStatus.STATUS_EXECUTING, ActionStatus.STATUS_CANCELING, ActionStatus.STATUS_CANCELED },
            client.Statuses.ToArray());
    }

    /// <summary>A reference client that counts its hooks and notes each status it was told of.</summary>
    private sealed class RecordingClient : ActionClient<FibonacciAction, FibonacciActionGoal, FibonacciActionResult, FibonacciActionFeedback, FibonacciGoal, FibonacciResult, FibonacciFeedback>
    {
        private int feedbacks;
        private int results;

        public RecordingClient(string actionName, RosSocket rosSocket)
        {
            this.actionName = actionName;
            this.rosSocket = rosSocket;
            action = new FibonacciAction();
        }

        public FibonacciAction Shared => action;

        public ConcurrentQueue<ActionStatus> Statuses { get; } = new();

        public int Feedbacks => System.Threading.Volatile.Read(ref feedbacks);

        public int Results => System.Threading.Volatile.Read(ref results);

        public void Send(int order)
        {
            SetActionGoal(new FibonacciGoal { order = order });
            SendGoal();
        }

        public override void SetActionGoal(FibonacciGoal goal, bool feedback = true, int fragmentSize = int.MaxValue, string compression = "none")
        {
            action.action_goal.args = goal;
            action.action_goal.feedback = feedback;
        }

        public override FibonacciActionGoal GetActionGoal() => action.action_goal;

        protected override void OnStatusUpdated() => Statuses.Enqueue((ActionStatus)goalStatus.status);

        protected override void OnFeedbackReceived() => System.Threading.Interlocked.Increment(ref feedbacks);

        protected override void OnResultReceived() => System.Threading.Interlocked.Increment(ref results);
    }
}

namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Fib = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

/// <summary>rosbridge's ROS 2 action operations as RosSocket speaks them (docs/rosbridge-protocol.md, ROS 2 actions), over real WebSockets.</summary>
[TestKind(Kind.Integration)]
public class RosSocketActionTests : LoopbackSocketTest
{
    private const string FibonacciType = "action_tutorials_interfaces/action/Fibonacci";
    public RosSocketActionTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_goal_gets_its_feedback_in_order_and_then_its_result(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        bridge.OnText = async (connection, text) =>
        {
            using var document = JsonDocument.Parse(text);
            JsonElement goal = document.RootElement;
            if (goal.GetProperty("op").GetString() != "send_action_goal")
            {
                return;
            }

            string? id = goal.GetProperty("id").GetString();
            string? action = goal.GetProperty("action").GetString();
            for (int n = 1; n <= 3; n++)
            {
                await connection.SendAsync(LoopbackBridge.ToJson(new { op = "action_feedback", id, action, values = new { partial_sequence = Enumerable.Range(0, n).ToArray() } }));
            }

            await connection.SendAsync(LoopbackBridge.ToJson(new { op = "action_result", id, action, values = new { sequence = new[] { 0, 1, 1 } }, status = 4, result = true }));
        };
        string action = UniqueName.For("/fibonacci");
        var events = new ConcurrentQueue<string>();
        var result = new TaskCompletionSource<ActionResultReceived<Fib.FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);

        string id = socket.SendActionGoal<Fib.FibonacciGoal, Fib.FibonacciFeedback, Fib.FibonacciResult>(
            action,
            FibonacciType,
            new Fib.FibonacciGoal { order = 3 },
            feedback => events.Enqueue("feedback " + feedback.partial_sequence.Length),
            r =>
            {
                events.Enqueue("result");
                result.TrySetResult(r);
            });
        ActionResultReceived<Fib.FibonacciResult> ended = await result.Task.WaitAsync(Bound);
        JsonElement sent = await bridge.WaitForOpAsync("send_action_goal");

        Assert.Equal(new[] { "feedback 1", "feedback 2", "feedback 3", "result" }, events.ToArray());
        Assert.Equal(id, ended.GoalId);
        Assert.Equal(4, ended.Status);
        Assert.True(ended.Result);
        Assert.Equal(new[] { 0, 1, 1 }, ended.Values!.sequence);
        Assert.Null(ended.Error);
        Assert.Equal(0, socket.PendingActionGoals);
        Assert.Equal(id, sent.GetProperty("id").GetString());
        Assert.Equal(FibonacciType, sent.GetProperty("action_type").GetString());
        Assert.Equal(3, sent.GetProperty("args").GetProperty("order").GetInt32());
        Assert.True(sent.GetProperty("feedback").GetBoolean());
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_refused_goal_surfaces_the_bridges_error_text(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string action = UniqueName.For("/nobody");
        var result = new TaskCompletionSource<ActionResultReceived<Fib.FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);

        string id = socket.SendActionGoal<Fib.FibonacciGoal, Fib.FibonacciFeedback, Fib.FibonacciResult>(action, FibonacciType, new Fib.FibonacciGoal(), null, r => result.TrySetResult(r));
        await bridge.WaitForOpAsync("send_action_goal");
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "action_result", id, action, values = "Action server not available ✓", status = 0, result = false }));
        ActionResultReceived<Fib.FibonacciResult> ended = await result.Task.WaitAsync(Bound);

        Assert.False(ended.Result);
        Assert.Equal(0, ended.Status);
        Assert.Null(ended.Values);
        Assert.Equal("Action server not available ✓", ended.Error);
        Assert.Equal(0, socket.PendingActionGoals);
    }

    [Theory]
    [InlineData("99")]
    [InlineData("-1")]
    [InlineData("4.5")]
    [InlineData("\"4\"")]
    public async Task A_result_with_a_status_outside_goal_status_codes_ends_the_goal_aborted_with_an_error_naming_it(string status)
    {
        await using LoopbackSession session = await StartAsync("net");
        (LoopbackBridge bridge, RosSocket socket) = session;
        string action = UniqueName.For("/odd_status");
        var result = new TaskCompletionSource<ActionResultReceived<Fib.FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);

        string id = socket.SendActionGoal<Fib.FibonacciGoal, Fib.FibonacciFeedback, Fib.FibonacciResult>(action, FibonacciType, new Fib.FibonacciGoal(), null, r => result.TrySetResult(r));
        await bridge.WaitForOpAsync("send_action_goal");
        await bridge.SendAsync("{\"op\":\"action_result\",\"id\":\"" + id + "\",\"action\":\"" + action + "\",\"values\":{\"sequence\":[0,1]},\"status\":" + status + ",\"result\":true}");
        ActionResultReceived<Fib.FibonacciResult> ended = await result.Task.WaitAsync(Bound);

        Assert.Equal(RosSocket.ActionStatusAborted, ended.Status);
        Assert.False(ended.Result);
        Assert.Equal($"the bridge ended the goal with status {status}, which is no action_msgs/GoalStatus code (0 to 6)", ended.Error);
        Assert.Equal(0, socket.PendingActionGoals);
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task A_canceled_goal_sends_its_own_id_and_ends_with_the_status_the_bridge_reports(string transport)
    {
        await using LoopbackSession session = await StartAsync(transport);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string action = UniqueName.For("/fibonacci");
        var result = new TaskCompletionSource<ActionResultReceived<Fib.FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);

        string id = socket.SendActionGoal<Fib.FibonacciGoal, Fib.FibonacciFeedback, Fib.FibonacciResult>(action, FibonacciType, new Fib.FibonacciGoal { order = 9 }, null, r => result.TrySetResult(r));
        socket.CancelActionGoal(action, id);
        JsonElement cancel = await bridge.WaitForOpAsync("cancel_action_goal");
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "action_result", id, action, values = new { sequence = Array.Empty<int>() }, status = 5, result = true }));
        ActionResultReceived<Fib.FibonacciResult> ended = await result.Task.WaitAsync(Bound);

        Assert.Equal(id, cancel.GetProperty("id").GetString());
        Assert.Equal(action, cancel.GetProperty("action").GetString());
        Assert.Equal(5, ended.Status);
        Assert.True(ended.Result);
        Assert.Empty(ended.Values!.sequence);
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task An_advertised_action_receives_goals_and_cancels_and_answers_with_the_bridges_ids(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string action = UniqueName.For("/served");
        var goals = new ConcurrentQueue<ActionGoalReceived<Fib.FibonacciGoal>>();
        var cancels = new ConcurrentQueue<string>();
        socket.AdvertiseAction<Fib.FibonacciGoal>(action, FibonacciType, goals.Enqueue, cancels.Enqueue);
        JsonElement advertisement = await bridge.WaitForOpAsync("advertise_action");
        string goalId = $"action_goal:{action}:1";

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "send_action_goal", id = goalId, action, action_type = FibonacciType, args = new { order = 7 }, feedback = true }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "cancel_action_goal", id = goalId, action }));
        await Poll.UntilAsync(() => goals.Count == 1 && cancels.Count == 1, "the goal and its cancel");
        socket.SendActionFeedback(action, goalId, new Fib.FibonacciFeedback { partial_sequence = new[] { 0, 1 } });
        socket.SendActionResult(action, goalId, new Fib.FibonacciResult { sequence = new[] { 0, 1 } }, 5, true);
        JsonElement feedback = await bridge.WaitForOpAsync("action_feedback");
        JsonElement ended = await bridge.WaitForOpAsync("action_result");

        Assert.Equal(FibonacciType, advertisement.GetProperty("type").GetString());
        Assert.Equal(new ActionGoalReceived<Fib.FibonacciGoal>(goalId, action, goals.Single().Goal, true), goals.Single());
        Assert.Equal(7, goals.Single().Goal.order);
        Assert.Equal(goalId, cancels.Single());
        Assert.Equal("{\"op\":\"action_feedback\",\"id\":\"" + goalId + "\",\"action\":\"" + action + "\",\"values\":{\"partial_sequence\":[0,1]}}", bridge.Received.Single(t => t.Contains("\"action_feedback\"", StringComparison.Ordinal)));
        Assert.Equal(goalId, feedback.GetProperty("id").GetString());
        Assert.Equal("{\"op\":\"action_result\",\"id\":\"" + goalId + "\",\"action\":\"" + action + "\",\"values\":{\"sequence\":[0,1]},\"status\":5,\"result\":true}", bridge.Received.Single(t => t.Contains("\"action_result\"", StringComparison.Ordinal)));
        Assert.Equal(goalId, ended.GetProperty("id").GetString());
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_goal_whose_args_do_not_fit_is_aborted_at_once_with_result_false_and_no_values(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string action = UniqueName.For("/picky");
        var goals = new ConcurrentQueue<ActionGoalReceived<Fib.FibonacciGoal>>();
        socket.AdvertiseAction<Fib.FibonacciGoal>(action, FibonacciType, goals.Enqueue, _ => { });
        await bridge.WaitForOpAsync("advertise_action");

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "send_action_goal", id = "action_goal:bad:1", action, action_type = FibonacciType, args = new { order = "seven" }, feedback = true }));
        JsonElement refusal = await bridge.WaitForOpAsync("action_result");

        // roslibjs's setFailed shape, which rosbridge's action_result.py turns into an abort; a
        // string values (an error text) would fail its type check and leave the goal open for ever.
        Assert.Equal("{\"op\":\"action_result\",\"id\":\"action_goal:bad:1\",\"action\":\"" + action + "\",\"status\":6,\"result\":false}", bridge.Received.Single(t => t.Contains("\"action_result\"", StringComparison.Ordinal)));
        Assert.Equal("action_goal:bad:1", refusal.GetProperty("id").GetString());
        Assert.Empty(goals);
    }
}

namespace RosSharp.Tests.Actions.Ros2;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionServer;

// The exact action_result frames a ROS 2 action server of ours sends when a goal fails. The real
// ROS 2 bridge (capabilities/action_result.py) type-checks values as a dict and silently drops the
// whole message otherwise, so the ROS caller's goal would never end; with result:false it aborts
// the goal and ignores values; with result:true and status 6 it aborts the goal with the result.
[TestKind(Kind.Integration)]
public class AdvertiserAnswerFrameTests : LoopbackSocketTest
{
    private const string FibonacciType = "action_tutorials_interfaces/action/Fibonacci";

    public AdvertiserAnswerFrameTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_goal_the_validator_refuses_is_answered_result_false_with_no_values_and_the_reason_is_logged(string transport, string serializer)
    {
        var log = new ConcurrentQueue<string>();
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync(transport, serializer, bridge, log);
        string action = UniqueName.For("/picky");
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            socket, action, _ => Task.FromResult(new FibonacciResult()), validate: g => g.order < 1 ? "order below 1, refused" : null);

        string frame = await SendGoalAndReadResultFrameAsync(bridge, server.Start, action, "action_goal:picky:1", 0);

        Assert.Equal($"{{\"op\":\"action_result\",\"id\":\"action_goal:picky:1\",\"action\":\"{action}\",\"status\":6,\"result\":false}}", frame);
        Assert.Contains(log, line => line.Contains("order below 1, refused", StringComparison.Ordinal));
        AssertNoAnswerCarriesAStringValues(bridge);
    }

    [Fact]
    public async Task A_handler_that_throws_aborts_its_goal_with_result_false_and_no_values_and_the_exception_is_logged()
    {
        var log = new ConcurrentQueue<string>();
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync("net", "microsoft", bridge, log);
        string action = UniqueName.For("/throwing");
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            socket, action, _ => throw new InvalidOperationException("the handler broke"));

        string frame = await SendGoalAndReadResultFrameAsync(bridge, server.Start, action, "action_goal:throwing:1", 3);

        Assert.Equal($"{{\"op\":\"action_result\",\"id\":\"action_goal:throwing:1\",\"action\":\"{action}\",\"status\":6,\"result\":false}}", frame);
        Assert.Contains(log, line => line.Contains("the handler broke", StringComparison.Ordinal));
        AssertNoAnswerCarriesAStringValues(bridge);
    }

    [Fact]
    public async Task An_abort_with_a_partial_result_is_sent_as_status_6_with_result_true_and_that_result()
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync("net", "newtonsoft", bridge, new ConcurrentQueue<string>());
        string action = UniqueName.For("/partial");
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, action, goal =>
        {
            var partial = new FibonacciResult { sequence = new[] { 0, 1, 1 } };
            goal.SetAborted(partial, "ran out of room");
            return Task.FromResult(partial);
        });

        string frame = await SendGoalAndReadResultFrameAsync(bridge, server.Start, action, "action_goal:partial:1", 9);

        // result:false would make rosbridge drop the partial result; result:true with status 6 keeps it and still aborts.
        Assert.Equal($"{{\"op\":\"action_result\",\"id\":\"action_goal:partial:1\",\"action\":\"{action}\",\"values\":{{\"sequence\":[0,1,1]}},\"status\":6,\"result\":true}}", frame);
    }

    [Fact]
    public async Task The_reference_Fibonacci_server_refuses_order_0_with_result_false_and_no_values()
    {
        var log = new ConcurrentQueue<string>();
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync("net", "microsoft", bridge, log);
        string action = UniqueName.For("/fibonacci");
        var server = new FibonacciActionServer(action, socket, log.Enqueue) { StepDelay = TimeSpan.Zero };

        string frame = await SendGoalAndReadResultFrameAsync(bridge, server.Initialize, action, "action_goal:fibonacci:1", 0);

        Assert.Equal($"{{\"op\":\"action_result\",\"id\":\"action_goal:fibonacci:1\",\"action\":\"{action}\",\"status\":6,\"result\":false}}", frame);
        Assert.Contains("Fibonacci Action Server: " + FibonacciSequence.OrderTooSmall, log);
        AssertNoAnswerCarriesAStringValues(bridge);
        server.Terminate();
    }

    [Theory]
    [InlineData("it broke", false)]
    [InlineData(6, false)]
    [InlineData(null, true)]
    public async Task A_result_rosbridge_would_drop_is_refused_before_anything_is_sent(object? values, bool succeeded)
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync("net", "microsoft", bridge, new ConcurrentQueue<string>());

        ArgumentException refused = Assert.Throws<ArgumentException>(() => socket.SendActionResult("/any", "action_goal:any:1", values, 6, succeeded));
        // Messages leave in order: once this feedback has arrived, anything sent before it has too.
        socket.SendActionFeedback("/any", "action_goal:any:1", new FibonacciFeedback());
        await bridge.WaitForOpAsync("action_feedback");

        Assert.Equal("result", refused.ParamName);
        Assert.DoesNotContain(bridge.Received, text => text.Contains("\"action_result\"", StringComparison.Ordinal));
    }

    /// <summary>What an advertiser must never send: an action_result or service_response whose values is not an object.</summary>
    internal static void AssertNoAnswerCarriesAStringValues(LoopbackBridge bridge)
    {
        foreach (JsonElement answer in bridge.ReceivedOps("action_result").Concat(bridge.ReceivedOps("service_response")))
        {
            if (answer.TryGetProperty("values", out JsonElement values))
            {
                Assert.True(values.ValueKind == JsonValueKind.Object, $"values must be an object: {answer.GetRawText()}");
            }
        }
    }

    private Task<RosSocket> ConnectAsync(string transport, string serializer, LoopbackBridge bridge, ConcurrentQueue<string> log) =>
        TestTransports.ConnectAsync(transport, serializer, bridge.Uri, Output, options => options with
        {
            Log = line =>
            {
                log.Enqueue(line);
                Output.WriteLine(line);
            },
        });

    private static async Task<string> SendGoalAndReadResultFrameAsync(LoopbackBridge bridge, Action start, string action, string goalId, int order)
    {
        start();
        await bridge.WaitForOpAsync("advertise_action");
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "send_action_goal", id = goalId, action, action_type = FibonacciType, args = new { order }, feedback = true }));
        await bridge.WaitForOpAsync("action_result");
        return bridge.Received.Single(t => t.Contains("\"action_result\"", StringComparison.Ordinal));
    }
}

namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using M = RosSharp.RosBridgeClient.MessageTypes;
using M2 = ros2::RosSharp.RosBridgeClient.MessageTypes;

/// <summary>Messages over real WebSockets, on both transports and with both serializers.</summary>
[TestKind(Kind.Integration)]
public class RosSocketMessagingTests : LoopbackSocketTest
{
    private const string NonAscii = "héllo wörld ✓ 日本語 🤖";
    public RosSocketMessagingTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task Non_ascii_text_survives_both_directions_as_utf8(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/ünïcode");
        var received = new TaskCompletionSource<string>(TaskCreationOptions.RunContinuationsAsynchronously);
        string advertisement = socket.Advertise<M.Std.String>(topic);
        socket.Subscribe<M.Std.String>(topic, message => received.TrySetResult(message.data));

        await socket.PublishAsync(advertisement, new M.Std.String { data = NonAscii }).AsTask().WaitAsync(Bound);
        JsonElement publish = await bridge.WaitForOpAsync("publish");
        await bridge.WaitForOpAsync("subscribe");
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = NonAscii } })).WaitAsync(Bound);

        Assert.Equal(NonAscii, publish.GetProperty("msg").GetProperty("data").GetString());
        Assert.Contains(bridge.Received, text => text.Contains($"\"{NonAscii}\"", StringComparison.Ordinal) && text.Contains(topic, StringComparison.Ordinal));
        Assert.Equal(NonAscii, await received.Task.WaitAsync(Bound));
        Assert.Empty(bridge.Errors);
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_status_message_from_the_bridge_reaches_StatusReceived(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        var statuses = new ConcurrentQueue<RosStatusMessage>();
        socket.StatusReceived += (_, status) => statuses.Enqueue(status);

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "status", id = "publish:/x:1", level = "error", msg = "Topic /x does not exist ✓" }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "status", level = "warning", msg = "careful" }));
        await Poll.UntilAsync(() => statuses.Count == 2, "two statuses");

        Assert.Equal(new[] { new RosStatusMessage("error", "Topic /x does not exist ✓", "publish:/x:1"), new RosStatusMessage("warning", "careful", null) }, statuses.ToArray());
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_fragmented_message_sent_out_of_order_reaches_the_subscription_once_and_whole(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/fragmented");
        string text = string.Concat(Enumerable.Repeat("héllo wörld ✓ 日本語 \"quoted\" ", 20));
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<M.Std.String>(topic, message => received.Enqueue(message.data));
        await bridge.WaitForOpAsync("subscribe");
        string whole = LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = text } });
        string[] slices = Enumerable.Range(0, 5).Select(i => whole.Substring(i * whole.Length / 5, ((i + 1) * whole.Length / 5) - (i * whole.Length / 5))).ToArray();

        foreach (int num in new[] { 3, 0, 4, 1, 1, 2 })
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "fragment", id = "fragmented message 1", data = slices[num], num, total = slices.Length }));
        }

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "after" } }));
        await Poll.UntilAsync(() => received.Contains("after"), "the message after the fragments");

        Assert.Equal(new[] { text, "after" }, received.ToArray());
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task Malformed_and_unexpected_messages_are_skipped_and_delivery_goes_on(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/robust");
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<M.Std.String>(topic, message => received.Enqueue(message.data));
        await bridge.WaitForOpAsync("subscribe");
        string[] junk =
        {
            "not json at all",
            "[1,2,3]",
            "{\"op\":",
            "{}",
            "{\"op\":42}",
            "{\"op\":\"no_such_op\"}",
            "{\"op\":\"publish\",\"msg\":{\"data\":\"no topic\"}}",
            "{\"op\":\"publish\",\"topic\":\"/nobody_listens\",\"msg\":{\"data\":\"x\"}}",
            "{\"op\":\"publish\",\"topic\":\"" + topic + "\"}",
            "{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":{\"data\":5}}",
            "{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":[1]}",
            "{\"op\":\"action_result\",\"id\":\"no such goal\",\"status\":4,\"result\":true}",
            "{\"op\":\"action_feedback\",\"id\":\"no such goal\",\"values\":{}}",
            "{\"op\":\"call_service\",\"id\":\"x\",\"service\":\"/not_offered\"}",
            "{\"op\":\"fragment\",\"id\":\"f\",\"data\":\"x\",\"num\":5,\"total\":2}",
            "{\"op\":\"fragment\",\"id\":\"f\",\"data\":7,\"num\":0,\"total\":2}",
            "{\"op\":\"fragment\",\"id\":\"g\",\"data\":\"not json either\",\"num\":0,\"total\":1}",
            "{\"op\":\"status\"}",
        };

        foreach (string text in junk)
        {
            await bridge.SendAsync(text);
        }

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "still here" } }));
        await Poll.UntilAsync(() => received.Contains("still here"), "the good message after the junk");

        Assert.Equal(new[] { "still here" }, received.ToArray());
        Assert.Equal(RosSocketState.Connected, socket.State);
        await RosSocketServiceTests.AssertStillWorksAsync(bridge, socket);
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task Every_outgoing_operation_that_takes_an_id_carries_a_unique_one(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        bridge.OnText = async (connection, text) =>
        {
            using var document = JsonDocument.Parse(text);
            JsonElement message = document.RootElement;
            string? id = message.TryGetProperty("id", out JsonElement i) ? i.GetString() : null;
            switch (message.GetProperty("op").GetString())
            {
                case "call_service":
                    await connection.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id, service = message.GetProperty("service").GetString(), values = new { data = "ok" }, result = true }));
                    break;
                case "send_action_goal":
                    await connection.SendAsync(LoopbackBridge.ToJson(new { op = "action_result", id, action = message.GetProperty("action").GetString(), values = new { sequence = new[] { 0, 1 } }, status = 4, result = true }));
                    break;
            }
        };
        string topic = UniqueName.For("/ids");
        string action = UniqueName.For("/fibonacci");
        var results = new ConcurrentQueue<int>();

        string first = socket.Advertise<M.Std.String>(topic);
        string second = socket.Advertise<M.Std.String>(topic + "_2");
        for (int i = 0; i < 5; i++)
        {
            socket.Publish(first, new M.Std.String { data = "a" });
            socket.Publish(second, new M.Std.String { data = "b" });
        }

        socket.Unadvertise(first);
        string kept = socket.Subscribe<M.Std.String>(topic, _ => { });
        string dropped = socket.Subscribe<M.Std.String>(topic, _ => { });
        socket.Unsubscribe(dropped);
        for (int i = 0; i < 3; i++)
        {
            await socket.CallServiceAsync<M.Std.String, M.Std.String>(UniqueName.For("/service"), new M.Std.String()).WaitAsync(Bound);
        }

        string[] goals = Enumerable.Range(0, 2).Select(order => socket.SendActionGoal<M2.ActionTutorialsInterfaces.FibonacciGoal, M2.ActionTutorialsInterfaces.FibonacciFeedback, M2.ActionTutorialsInterfaces.FibonacciResult>(
            action, "action_tutorials_interfaces/action/Fibonacci", new M2.ActionTutorialsInterfaces.FibonacciGoal { order = order }, null, r => results.Enqueue(r.Status))).ToArray();
        socket.CancelActionGoal(action, goals[0]);
        socket.SetLevel("warning");
        socket.SetLevel("warning");
        await Poll.UntilAsync(() => results.Count == 2 && bridge.CountOf("set_level") == 2 && bridge.CountOf("cancel_action_goal") == 1, "both results and the last messages");

        string[] originating = { "advertise", "publish", "subscribe", "call_service", "send_action_goal", "set_level" };
        JsonElement[] sent = bridge.ReceivedMessages().Where(m => originating.Contains(m.GetProperty("op").GetString())).ToArray();
        string?[] ids = sent.Select(m => m.TryGetProperty("id", out JsonElement id) ? id.GetString() : null).ToArray();
        Assert.Equal(2 + 10 + 2 + 3 + 2 + 2, sent.Length);
        Assert.All(ids, id => Assert.False(string.IsNullOrEmpty(id)));
        Assert.Equal(ids.Length, ids.Distinct(StringComparer.Ordinal).Count());
        // Correlated operations reuse the id they refer to, as rosbridge requires.
        Assert.Equal(dropped, bridge.ReceivedOps("unsubscribe").Single().GetProperty("id").GetString());
        Assert.Equal(first, bridge.ReceivedOps("unadvertise").Single().GetProperty("id").GetString());
        Assert.Equal(goals[0], bridge.ReceivedOps("cancel_action_goal").Single().GetProperty("id").GetString());
        Assert.Equal(new[] { first, second, kept, dropped }, bridge.ReceivedOps("advertise").Concat(bridge.ReceivedOps("subscribe")).Select(m => m.GetProperty("id").GetString()));
        Assert.Equal(goals, bridge.ReceivedOps("send_action_goal").Select(m => m.GetProperty("id").GetString()));
        Assert.Equal(new[] { 4, 4 }, results.ToArray());
        Assert.Empty(bridge.Errors);
    }
}

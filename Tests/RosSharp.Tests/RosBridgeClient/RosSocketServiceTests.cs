namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Diagnostics;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using M = RosSharp.RosBridgeClient.MessageTypes;

/// <summary>Service calls made from a socket and services offered by one, over real WebSockets.</summary>
[TestKind(Kind.Integration)]
public class RosSocketServiceTests : LoopbackSocketTest
{
    public RosSocketServiceTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_call_without_a_response_fails_with_a_timeout_within_its_limit_and_is_forgotten(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string service = UniqueName.For("/silent");
        TimeSpan limit = TimeSpan.FromMilliseconds(300);
        var clock = Stopwatch.StartNew();

        Task<M.Std.String> call = socket.CallServiceAsync<M.Std.String, M.Std.String>(service, new M.Std.String(), limit);
        Assert.Equal(1, socket.PendingServiceCalls);
        var error = await Assert.ThrowsAsync<RosTimeoutException>(() => call.WaitAsync(Bound));

        Assert.InRange(clock.Elapsed, limit - TimeSpan.FromMilliseconds(50), TimeSpan.FromSeconds(5));
        Assert.Contains(service, error.Message, StringComparison.Ordinal);
        Assert.Equal(0, socket.PendingServiceCalls);
        // A response that arrives too late is ignored, and the connection is still fine.
        string id = (await bridge.WaitForOpAsync("call_service")).GetProperty("id").GetString()!;
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id, service, values = new { data = "late" }, result = true }));
        await AssertStillWorksAsync(bridge, socket);
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_response_for_an_unknown_id_is_ignored_and_the_connection_keeps_working(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string service = UniqueName.For("/add");
        Task<M.Std.String> call = socket.CallServiceAsync<M.Std.String, M.Std.String>(service, new M.Std.String { data = "question" });
        string id = (await bridge.WaitForOpAsync("call_service")).GetProperty("id").GetString()!;

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id = "call_service:/nobody:999", service, values = new { data = "wrong" }, result = true }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", service, values = "no id at all", result = false }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id = 7, service, result = false }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id, service, values = new { data = "answer" }, result = true }));

        Assert.Equal("answer", (await call.WaitAsync(Bound)).data);
        Assert.Equal(0, socket.PendingServiceCalls);
        await AssertStillWorksAsync(bridge, socket);
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task A_refused_call_fails_with_the_bridges_error_text(string transport)
    {
        await using LoopbackSession session = await StartAsync(transport);
        (LoopbackBridge bridge, RosSocket socket) = session;
        bridge.OnText = (connection, text) =>
        {
            JsonElement call = JsonDocument.Parse(text).RootElement;
            return call.GetProperty("op").GetString() == "call_service"
                ? connection.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id = call.GetProperty("id").GetString(), service = call.GetProperty("service").GetString(), values = "Service /missing does not exist", result = false }))
                : Task.CompletedTask;
        };

        var error = await Assert.ThrowsAsync<RosServiceException>(() => socket.CallServiceAsync<M.Std.String, M.Std.String>("/missing", new M.Std.String()).WaitAsync(Bound));

        Assert.Equal("/missing", error.Service);
        Assert.Equal("Service /missing does not exist", error.Error);
        Assert.Equal(0, socket.PendingServiceCalls);
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task CallService_returns_the_id_it_sends_and_hands_the_response_to_the_handler(string transport)
    {
        await using LoopbackSession session = await StartAsync(transport, "newtonsoft");
        (LoopbackBridge bridge, RosSocket socket) = session;
        var response = new TaskCompletionSource<string>(TaskCreationOptions.RunContinuationsAsynchronously);

        string id = socket.CallService<M.Std.String, M.Std.String>("/echo", r => response.TrySetResult(r.data), new M.Std.String { data = "ping" });
        JsonElement call = await bridge.WaitForOpAsync("call_service");
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id, service = "/echo", values = new { data = "pong" }, result = true }));

        Assert.Equal(id, call.GetProperty("id").GetString());
        Assert.Equal("ping", call.GetProperty("args").GetProperty("data").GetString());
        Assert.Equal("pong", await response.Task.WaitAsync(Bound));
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task An_advertised_service_answers_the_bridges_calls_with_their_ids(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string service = UniqueName.For("/shout");
        socket.AdvertiseService<M.Std.String, M.Std.String>(service, (M.Std.String request, out M.Std.String response) =>
        {
            if (request.data == "boom")
            {
                throw new InvalidOperationException("the handler broke");
            }

            response = new M.Std.String { data = request.data.ToUpperInvariant() };
            return request.data.Length > 0;
        });
        JsonElement advertisement = await bridge.WaitForOpAsync("advertise_service");

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "call_service", id = $"service_request:{service}:1", service, args = new { data = "héllo" } }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "call_service", id = $"service_request:{service}:2", service, args = new { data = "" } }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "call_service", id = $"service_request:{service}:3", service, args = new { data = "boom" } }));
        await Poll.UntilAsync(() => bridge.CountOf("service_response") == 3, "three responses");
        JsonElement[] responses = bridge.ReceivedOps("service_response").ToArray();

        Assert.Equal("std_msgs/String", advertisement.GetProperty("type").GetString());
        Assert.Equal(new[] { $"service_request:{service}:1", $"service_request:{service}:2", $"service_request:{service}:3" }, Array.ConvertAll(responses, r => r.GetProperty("id").GetString()));
        Assert.True(responses[0].GetProperty("result").GetBoolean());
        Assert.Equal("HÉLLO", responses[0].GetProperty("values").GetProperty("data").GetString());
        // A refusal and a throw leave exactly this: rosbridge (ros1 and ros2 service_response.py)
        // drops an answer whose values are missing or not an object, and its caller waits for ever.
        string[] frames = bridge.Received.Where(t => t.Contains("\"service_response\"", StringComparison.Ordinal)).ToArray();
        Assert.Equal($"{{\"op\":\"service_response\",\"id\":\"service_request:{service}:2\",\"service\":\"{service}\",\"values\":{{}},\"result\":false}}", frames[1]);
        Assert.Equal($"{{\"op\":\"service_response\",\"id\":\"service_request:{service}:3\",\"service\":\"{service}\",\"values\":{{}},\"result\":false}}", frames[2]);
    }

    /// <summary>A publish still goes out and a message still comes in.</summary>
    internal static async Task AssertStillWorksAsync(LoopbackBridge bridge, RosSocket socket)
    {
        string topic = UniqueName.For("/still_alive");
        var received = new TaskCompletionSource<string>(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.Subscribe<M.Std.String>(topic, m => received.TrySetResult(m.data));
        await socket.PublishAsync(socket.Advertise<M.Std.String>(topic), new M.Std.String { data = "out" }).AsTask().WaitAsync(Bound);
        await bridge.WaitForOpAsync("publish", m => m.GetProperty("topic").GetString() == topic);
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "in" } }));

        Assert.Equal("in", await received.Task.WaitAsync(Bound));
        Assert.Equal(RosSocketState.Connected, socket.State);
        Assert.Empty(bridge.Errors);
    }
}

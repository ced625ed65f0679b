namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Fib = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using M = RosSharp.RosBridgeClient.MessageTypes;

/// <summary>
/// The parsed document of a received frame (System.Text.Json's, pooled) is given back once the
/// frame is handled, and never while a reader queued off the receive loop has still to read it:
/// each consumer is blocked on its first message while later frames arrive, then reads the rest.
/// </summary>
[TestKind(Kind.Integration)]
public class ReceivedDocumentLifetimeTests : LoopbackSocketTest
{
    private const int Count = 20;
    private const string FibonacciType = "action_tutorials_interfaces/action/Fibonacci";

    public ReceivedDocumentLifetimeTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task Messages_queued_behind_a_blocked_handler_are_read_whole_after_later_frames(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/queued");
        using Marker marker = await Marker.SubscribeAsync(bridge, socket);
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<M.Std.String>(topic, message =>
        {
            marker.WaitOnFirst();
            received.Enqueue(message.data);
        });
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 2, "both subscriptions");

        for (int i = 0; i < Count; i++)
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = Text(i) } }));
        }

        await marker.SendAsync();
        await Poll.UntilAsync(() => received.Count == Count, "every queued message");

        Assert.Equal(Enumerable.Range(0, Count).Select(Text).ToArray(), received.ToArray());
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Calls_queued_behind_a_blocked_service_handler_are_read_whole_after_later_frames(string serializer)
    {
        await using LoopbackSession session = await StartAsync("net", serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string service = UniqueName.For("/echo");
        using Marker marker = await Marker.SubscribeAsync(bridge, socket);
        socket.AdvertiseService<M.Std.String, M.Std.String>(service, (M.Std.String request, out M.Std.String response) =>
        {
            marker.WaitOnFirst();
            response = new M.Std.String { data = request.data };
            return true;
        });
        await bridge.WaitForOpAsync("advertise_service");

        for (int i = 0; i < Count; i++)
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "call_service", id = "service_request:" + i, service, args = new { data = Text(i) } }));
        }

        await marker.SendAsync();
        await Poll.UntilAsync(() => bridge.CountOf("service_response") == Count, "every call answered");

        Assert.Equal(
            Enumerable.Range(0, Count).Select(i => ("service_request:" + i, Text(i), true)).ToArray(),
            bridge.ReceivedOps("service_response").Select(r => (r.GetProperty("id").GetString()!, r.GetProperty("values").GetProperty("data").GetString()!, r.GetProperty("result").GetBoolean())).ToArray());
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Goals_queued_behind_a_blocked_goal_callback_are_read_whole_after_later_frames(string serializer)
    {
        await using LoopbackSession session = await StartAsync("net", serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string action = UniqueName.For("/served");
        using Marker marker = await Marker.SubscribeAsync(bridge, socket);
        var goals = new ConcurrentQueue<ActionGoalReceived<Fib.FibonacciGoal>>();
        socket.AdvertiseAction<Fib.FibonacciGoal>(
            action,
            FibonacciType,
            goal =>
            {
                marker.WaitOnFirst();
                goals.Enqueue(goal);
            },
            _ => { });
        await bridge.WaitForOpAsync("advertise_action");

        for (int i = 0; i < Count; i++)
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "send_action_goal", id = "action_goal:" + i, action, action_type = FibonacciType, args = new { order = i }, feedback = i % 2 == 0 }));
        }

        await marker.SendAsync();
        await Poll.UntilAsync(() => goals.Count == Count, "every goal");

        Assert.Equal(
            Enumerable.Range(0, Count).Select(i => ("action_goal:" + i, i, i % 2 == 0)).ToArray(),
            goals.Select(g => (g.GoalId, g.Goal.order, g.FeedbackRequested)).ToArray());
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Feedback_and_the_result_queued_behind_a_blocked_feedback_callback_are_read_whole_after_later_frames(string serializer)
    {
        await using LoopbackSession session = await StartAsync("net", serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string action = UniqueName.For("/sent");
        using Marker marker = await Marker.SubscribeAsync(bridge, socket);
        var feedback = new ConcurrentQueue<int[]>();
        var result = new TaskCompletionSource<ActionResultReceived<Fib.FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);
        string id = socket.SendActionGoal<Fib.FibonacciGoal, Fib.FibonacciFeedback, Fib.FibonacciResult>(
            action,
            FibonacciType,
            new Fib.FibonacciGoal { order = Count },
            f =>
            {
                marker.WaitOnFirst();
                feedback.Enqueue(f.partial_sequence);
            },
            r => result.TrySetResult(r));
        await bridge.WaitForOpAsync("send_action_goal");

        for (int n = 1; n <= Count; n++)
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "action_feedback", id, action, values = new { partial_sequence = Enumerable.Range(0, n).ToArray() } }));
        }

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "action_result", id, action, values = new { sequence = Enumerable.Range(100, Count).ToArray() }, status = 4, result = true }));
        await marker.SendAsync();
        ActionResultReceived<Fib.FibonacciResult> ended = await result.Task.WaitAsync(Bound);

        Assert.Equal(Enumerable.Range(1, Count).Select(n => Enumerable.Range(0, n).ToArray()).ToArray(), feedback.ToArray());
        Assert.Equal((4, true), (ended.Status, ended.Result));
        Assert.Equal(Enumerable.Range(100, Count).ToArray(), ended.Values!.sequence);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Responses_to_concurrent_calls_are_read_whole_by_their_callers(string serializer)
    {
        await using LoopbackSession session = await StartAsync("net", serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string service = UniqueName.For("/answered");
        bridge.OnText = async (connection, text) =>
        {
            using var document = JsonDocument.Parse(text);
            JsonElement call = document.RootElement;
            if (call.GetProperty("op").GetString() == "call_service")
            {
                string? data = call.GetProperty("args").GetProperty("data").GetString();
                await connection.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id = call.GetProperty("id").GetString(), service, values = new { data = data + " ✓" }, result = true }));
            }
        };

        M.Std.String[] answers = await Task.WhenAll(Enumerable.Range(0, Count).Select(i => socket.CallServiceAsync<M.Std.String, M.Std.String>(service, new M.Std.String { data = Text(i) }))).WaitAsync(Bound);

        Assert.Equal(Enumerable.Range(0, Count).Select(i => Text(i) + " ✓").ToArray(), answers.Select(a => a.data).ToArray());
    }

    private static string Text(int i) => $"message {i} — héllo wörld 🤖";

    /// <summary>
    /// A subscription on a topic of its own: the frame sent to it comes after the frames under
    /// test, so once its handler has run, the receive loop has handled all of them and given back
    /// its hold on each. The first consumer call waits for it.
    /// </summary>
    private sealed class Marker : IDisposable
    {
        private readonly ManualResetEventSlim arrived = new();
        private readonly LoopbackBridge bridge;
        private readonly string topic = UniqueName.For("/marker");
        private int calls;

        private Marker(LoopbackBridge bridge)
        {
            this.bridge = bridge;
        }

        public static async Task<Marker> SubscribeAsync(LoopbackBridge bridge, RosSocket socket)
        {
            var marker = new Marker(bridge);
            socket.Subscribe<M.Std.String>(marker.topic, _ => marker.arrived.Set());
            await bridge.WaitForOpAsync("subscribe", s => s.GetProperty("topic").GetString() == marker.topic);
            return marker;
        }

        /// <summary>On the first call only, waits (bounded) until the marker's frame has been handled.</summary>
        public void WaitOnFirst()
        {
            if (Interlocked.Increment(ref calls) == 1 && !arrived.Wait(Bound))
            {
                throw new TimeoutException("The marker frame did not arrive.");
            }
        }

        public Task SendAsync() => bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "marker" } }));

        public void Dispose() => arrived.Dispose();
    }
}

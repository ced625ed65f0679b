namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Text;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Serializers;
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

    [Fact]
    public void A_frames_document_is_given_back_when_handled_unless_a_reader_holds_it()
    {
        var topics = new TopicRegistry();
        MessagePayload? unheld = null;
        var held = new ConcurrentQueue<MessagePayload>();
        topics.AddSubscriber(new TopicSubscriber("s1", "/unheld", raw: false, payload => unheld = payload));
        topics.AddSubscriber(new TopicSubscriber("s2", "/held", raw: false, payload =>
        {
            payload.Retain();
            held.Enqueue(payload);
        }));
        IncomingOperations incoming = Create(topics);

        incoming.ReceiveFrame(Publish("/unheld", "gone"));
        for (int i = 0; i < 3; i++)
        {
            incoming.ReceiveFrame(Publish("/held", "kept " + i));
        }

        incoming.ReceiveFrame(Publish("/unheld", "gone again"));

        // Handled and held by nobody: its document was disposed, its pooled memory returned.
        Assert.Throws<ObjectDisposedException>(() => unheld!.Kind);
        Assert.Equal(new[] { "kept 0", "kept 1", "kept 2" }, held.Select(p => p.Deserialize<M.Std.String>().data).ToArray());
        MessagePayload first = held.First();
        first.Release();
        Assert.Throws<ObjectDisposedException>(() => first.Kind);
        Assert.Equal("kept 1", held.ElementAt(1).Deserialize<M.Std.String>().data);
    }

    [Fact]
    public void A_frame_held_twice_is_given_back_only_after_both_holds()
    {
        var topics = new TopicRegistry();
        var held = new ConcurrentQueue<MessagePayload>();
        foreach (string id in new[] { "a", "b" })
        {
            topics.AddSubscriber(new TopicSubscriber(id, "/twice", raw: false, payload =>
            {
                payload.Retain();
                held.Enqueue(payload);
            }));
        }

        IncomingOperations incoming = Create(topics);
        incoming.ReceiveFrame(Publish("/twice", "shared"));
        MessagePayload[] both = held.ToArray();

        both[0].Release();
        Assert.Equal("shared", both[1].Deserialize<M.Std.String>().data);
        both[1].Release();
        Assert.Throws<ObjectDisposedException>(() => both[1].Kind);
    }

    [Fact]
    public void What_a_payload_is_read_into_outlives_the_document_raw_json_too()
    {
        var topics = new TopicRegistry();
        MessagePayload? kept = null;
        topics.AddSubscriber(new TopicSubscriber("s", "/raw", raw: false, payload =>
        {
            payload.Retain();
            kept = payload;
        }));
        IncomingOperations incoming = Create(topics);
        incoming.ReceiveFrame(Encoding.UTF8.GetBytes("{\"op\":\"publish\",\"topic\":\"/raw\",\"msg\":{\"inner\":{\"a\":[1,\"ü\"]},\"data\":\"x\"}}"));

        WithRawJson read = kept!.Deserialize<WithRawJson>();
        kept.Release();

        Assert.Throws<ObjectDisposedException>(() => kept.Kind);
        Assert.Equal("{\"a\":[1,\"ü\"]}", read.inner!.Text);
        Assert.Equal("x", read.data);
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

    private static byte[] Publish(string topic, string data) => JsonSerializer.SerializeToUtf8Bytes(new { op = "publish", topic, msg = new { data } });

    private static IncomingOperations Create(TopicRegistry topics) => new(
        new RosSocketOptions(),
        MicrosoftSerializer.Instance,
        new LogSink(null, null),
        new Uri("ws://127.0.0.1:9/"),
        topics,
        new Registry<PendingCall>(),
        new Registry<ServiceProvider>(),
        new Registry<SentGoal>(),
        new Registry<ActionProvider>(),
        _ => { });

    /// <summary>A message class with a field the serializers keep as raw JSON text.</summary>
    public sealed class WithRawJson : Message
    {
        public RawJson? inner { get; set; }

        public string data { get; set; } = "";
    }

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

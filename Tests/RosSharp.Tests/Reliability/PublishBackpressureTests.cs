namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actionlib;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Bridge;
using RosSharp.Tests.Support;
using RosSharp.Tests.Support.Ros1;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// The outgoing queue is bounded by <see cref="RosSocketOptions.MaxQueuedPublishBytes"/> when the
/// connection stops taking messages: <see cref="RosSocket.PublishAsync"/> waits for room,
/// <see cref="RosSocket.Publish"/> waits at most <see cref="RosSocketOptions.PublishWaitWhenFull"/>
/// and then drops the oldest publishes, counted; nothing else is ever dropped. Alone in its
/// collection, because it measures the managed heap.
/// </summary>
[Collection(HeavyLoadCollection.Name)]
[TestKind(Kind.Integration)]
public class PublishBackpressureTests : LoopbackSocketTest
{
    private const long QueueBound = 1024 * 1024;

    // The characters of each test message's data; its JSON is a few dozen bytes more.
    private const int Size = 16 * 1024;

    public PublishBackpressureTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Fact]
    public async Task PublishAsync_completes_while_the_queue_has_room_then_waits_until_the_connection_takes_again_and_nothing_is_lost()
    {
        await using HeldSession held = await HeldSession.StartAsync(Output, o => o);
        RosSocket socket = held.Socket;
        Task pending = await held.FillUntilOneWaitsAsync();
        long queued = socket.QueuedPublishBytes;

        Assert.False(pending.IsCompleted);
        Assert.InRange(queued, QueueBound - (2 * Size), QueueBound);
        Assert.Equal(0, socket.DroppedPublishes);

        held.Gated.Release();
        await pending.WaitAsync(Bound);
        int total = held.Next;
        await Poll.UntilAsync(() => held.Bridge.CountOf("publish") == total, $"all {total} publishes to arrive", Bound);
        Assert.Equal(Enumerable.Range(0, total), held.Bridge.ReceivedOps("publish").Select(Number));
        Assert.Equal(0, socket.DroppedPublishes);
    }

    [Theory]
    [InlineData(0)]
    [InlineData(20)]
    public async Task A_plain_Publish_loop_against_a_server_that_stopped_reading_keeps_the_heap_bounded_and_counts_each_dropped_publish(int waitMilliseconds)
    {
        const int Count = 2000; // 2,000 × 64 KiB: 128 MiB offered, 32 times the bound.
        await using LoopbackSession session = await StartAsync("net", "microsoft", o => o with
        {
            MaxQueuedPublishBytes = 4 * QueueBound,
            PublishWaitWhenFull = TimeSpan.FromMilliseconds(waitMilliseconds),
        });
        (LoopbackBridge bridge, RosSocket socket) = session;
        TaskCompletionSource<bool> reading = StopReadingAtTheFirstPublish(bridge);
        string publication = socket.Advertise<Std.String>(UniqueName.For("/flood"));
        string padding = new('x', 64 * 1024);

        long heapBefore = GC.GetTotalMemory(forceFullCollection: true);
        for (int i = 0; i < Count; i++)
        {
            socket.Publish(publication, new Std.String { data = $"{i:D6}{padding}" });
        }

        long grew = GC.GetTotalMemory(forceFullCollection: true) - heapBefore;
        long dropped = socket.DroppedPublishes;
        Output.WriteLine($"heap grew {grew / 1024 / 1024} MiB; dropped {dropped} of {Count}; {socket.QueuedPublishBytes} bytes queued");

        // Generous: the bound, plus what the transport and the server in this process hold; today's
        // 128 MiB would be far over it.
        Assert.InRange(grew, long.MinValue, (4 * QueueBound) + (24L * 1024 * 1024));
        Assert.InRange(socket.QueuedPublishBytes, 0, 4 * QueueBound);
        Assert.InRange(dropped, Count / 2, Count - 1);

        reading.TrySetResult(true);
        await Poll.UntilAsync(() => bridge.CountOf("publish") == Count - dropped, $"the {Count - dropped} publishes not dropped to arrive", Bound);
        int[] arrived = bridge.ReceivedOps("publish").Select(Number).ToArray();
        // Oldest dropped first: what arrives is in order and ends with the last one published.
        Assert.Equal(arrived.OrderBy(n => n), arrived);
        Assert.Equal(Count - 1, arrived[^1]);
        Assert.Equal(dropped, socket.DroppedPublishes);
    }

    [Fact]
    public async Task A_service_call_made_while_publishes_are_being_dropped_is_still_sent_and_answered()
    {
        var lines = new ConcurrentQueue<string>();
        await using LoopbackSession session = await StartAsync("net", "microsoft", o => o with
        {
            MaxQueuedPublishBytes = QueueBound,
            PublishWaitWhenFull = TimeSpan.Zero,
            Log = RecordTo(lines),
        });
        (LoopbackBridge bridge, RosSocket socket) = session;
        TaskCompletionSource<bool> reading = StopReadingAtTheFirstPublish(bridge, answerCalls: true);
        string publication = socket.Advertise<Std.String>(UniqueName.For("/flood"));
        string service = UniqueName.For("/still_called");
        int next = 0;
        void PublishOne() => socket.Publish(publication, Text(next++));

        await PublishUntilAsync(PublishOne, () => socket.DroppedPublishes > 0, "the first publish to be dropped");
        Task<Std.String> call = socket.CallServiceAsync<Std.String, Std.String>(service, new Std.String { data = "ping" }, TimeSpan.FromSeconds(30));
        long droppedAtCall = socket.DroppedPublishes;
        // Enough more that every publish queued before the call is dropped after it.
        int queuedAtCall = (int)(socket.QueuedPublishBytes / Size) + 1;
        await PublishUntilAsync(PublishOne, () => socket.DroppedPublishes >= droppedAtCall + queuedAtCall + 10, "the publishes before the call to be dropped");

        reading.TrySetResult(true);
        Std.String response = await call.WaitAsync(Bound);

        Assert.Equal("pong", response.data);
        Assert.Single(bridge.ReceivedOps("call_service"), m => m.GetProperty("service").GetString() == service);
        Assert.Contains(lines, line => line.Contains("dropped", StringComparison.Ordinal) && line.Contains("publish", StringComparison.Ordinal));
    }

    [Fact]
    public async Task A_plain_Publish_on_a_full_queue_waits_for_room_and_drops_nothing_when_the_connection_takes_again_in_time()
    {
        await using HeldSession held = await HeldSession.StartAsync(Output, o => o with { PublishWaitWhenFull = TimeSpan.FromSeconds(60) });
        RosSocket socket = held.Socket;
        Task pendingAsync = await held.FillUntilOneWaitsAsync();

        int last = held.Next++;
        Task blocked = Task.Run(() => socket.Publish(held.Publication, Text(last)));
        await Poll.UntilAsync(() => socket.PublishersWaiting == 1, "the plain publish to wait for room", Bound);
        Assert.False(blocked.IsCompleted);
        held.Gated.Release();
        await blocked.WaitAsync(Bound);
        await pendingAsync.WaitAsync(Bound);

        int total = held.Next;
        await Poll.UntilAsync(() => held.Bridge.CountOf("publish") == total, $"all {total} publishes to arrive", Bound);
        Assert.Equal(0, socket.DroppedPublishes);
        Assert.Equal(Enumerable.Range(0, total).ToHashSet(), held.Bridge.ReceivedOps("publish").Select(Number).ToHashSet());
    }

    [Fact]
    public async Task A_ROS1_servers_feedback_on_a_full_queue_never_holds_its_loop_and_its_result_still_goes_out()
    {
        // A minute of PublishWaitWhenFull: a feedback that waited for room on the server's loop
        // would hold the goal's end far past the test's bound.
        await using HeldSession held = await HeldSession.StartAsync(Output, o => o with { PublishWaitWhenFull = TimeSpan.FromSeconds(60) });
        string action = UniqueName.For("/held_feedback");
        var context = new TaskCompletionSource<GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);
        // Larger than a test publish, so it cannot fit in what room the full queue has left.
        int[] sequence = Enumerable.Range(0, 2 * Size / 5).ToArray();
        await using ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult> server = FibonacciActions.Server(held.Socket, action, goal =>
        {
            context.TrySetResult(goal);
            goal.PublishFeedback(FibonacciActions.Feedback(sequence));
            return Task.FromResult(FibonacciActions.Result(0, 1, 1));
        });
        await held.Bridge.WaitForOpAsync("subscribe", m => m.GetProperty("topic").GetString() == action + "/goal");
        long droppedWhenFull = await held.FillWithPlainPublishesAsync();

        await held.Bridge.SendAsync(LoopbackBridge.ToJson(new
        {
            op = "publish",
            topic = action + "/goal",
            msg = new { header = new { seq = 0, stamp = new { secs = 0, nsecs = 0 }, frame_id = "" }, goal_id = new { stamp = new { secs = 0, nsecs = 0 }, id = "held-goal" }, goal = new { order = 2 } },
        }));
        GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult> goal = await context.Task.WaitAsync(Bound);

        // Still held: the goal ends on the loop without anything having been written.
        Assert.Equal(ActionStatus.SUCCEEDED, await goal.Completion.WaitAsync(Bound));
        Assert.True(held.Socket.DroppedPublishes > droppedWhenFull, "the feedback took its room from the oldest queued publish");

        held.Gated.Release();
        JsonElement result = await held.Bridge.WaitForOpAsync("publish", m => m.GetProperty("topic").GetString() == action + "/result", Bound);
        JsonElement feedback = await held.Bridge.WaitForOpAsync("publish", m => m.GetProperty("topic").GetString() == action + "/feedback", Bound);
        Assert.Equal("held-goal", result.GetProperty("msg").GetProperty("status").GetProperty("goal_id").GetProperty("id").GetString());
        Assert.Equal(new[] { 0, 1, 1 }, result.GetProperty("msg").GetProperty("result").GetProperty("sequence").EnumerateArray().Select(e => e.GetInt32()));
        Assert.Equal(sequence, feedback.GetProperty("msg").GetProperty("feedback").GetProperty("sequence").EnumerateArray().Select(e => e.GetInt32()));
    }

    [Fact]
    public async Task ROS2_action_feedback_on_a_full_queue_takes_room_from_the_oldest_publishes_at_once_and_the_result_follows_it()
    {
        await using HeldSession held = await HeldSession.StartAsync(Output, o => o with { PublishWaitWhenFull = TimeSpan.FromSeconds(60) });
        string action = UniqueName.For("/held_action");
        const string GoalId = "action_goal:held:1";
        long droppedWhenFull = await held.FillWithPlainPublishesAsync();

        // Returns at once; were feedback exempt from the bound, it would queue past it.
        held.Socket.SendActionFeedback(action, GoalId, Text(-1));
        held.Socket.SendActionResult(action, GoalId, new Std.String { data = "done" }, 4, true);

        Assert.True(held.Socket.DroppedPublishes > droppedWhenFull, "the feedback took its room from the oldest queued publish");
        Assert.InRange(held.Socket.QueuedPublishBytes, 0, QueueBound);
        held.Gated.Release();
        await held.Bridge.WaitForOpAsync("action_result", m => m.GetProperty("id").GetString() == GoalId, Bound);
        string[] ops = held.Bridge.ReceivedMessages().Select(m => m.GetProperty("op").GetString()!).Where(op => op.StartsWith("action_", StringComparison.Ordinal)).ToArray();
        Assert.Equal(new[] { "action_feedback", "action_result" }, ops);
    }

    [Fact]
    public async Task While_reconnecting_plain_publishes_past_the_bound_drop_the_oldest_and_the_newest_follow_the_restored_advertisement()
    {
        const int Count = 20;
        LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        int port = bridge.Uri.Port;
        await using RosSocket socket = await TestTransports.ConnectAsync("net", "microsoft", bridge.Uri, Output, o => o with
        {
            Reconnect = ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(20), MaxDelay = TimeSpan.FromMilliseconds(200) },
            MaxQueuedPublishBytes = 8 * Size,
            PublishWaitWhenFull = TimeSpan.Zero,
        });
        string publication = socket.Advertise<Std.String>(UniqueName.For("/while_away"));
        await bridge.WaitForOpAsync("advertise");
        await bridge.DisposeAsync();
        await Poll.UntilAsync(() => socket.State == RosSocketState.Reconnecting, "the socket to start reconnecting");

        for (int i = 0; i < Count; i++)
        {
            socket.Publish(publication, Text(i));
        }

        long dropped = socket.DroppedPublishes;
        await using LoopbackBridge restarted = await LoopbackBridge.StartAsync(port);
        await Poll.UntilAsync(() => restarted.CountOf("publish") == Count - dropped, $"the {Count - dropped} publishes kept to arrive", Bound);

        Assert.InRange(dropped, 1, Count - 1);
        Assert.Equal("advertise", restarted.ReceivedMessages()[0].GetProperty("op").GetString());
        Assert.Equal(Enumerable.Range((int)dropped, Count - (int)dropped), restarted.ReceivedOps("publish").Select(Number));
    }

    private static Std.String Text(int n) => new() { data = $"{n:D6}{new string('x', Size - 6)}" };

    private static int Number(JsonElement publish) => int.Parse(publish.GetProperty("msg").GetProperty("data").GetString()![..6], System.Globalization.CultureInfo.InvariantCulture);

    private static async Task PublishUntilAsync(Action publish, Func<bool> done, string what)
    {
        for (int i = 0; i < 100_000 && !done(); i++)
        {
            publish();
            if (i % 100 == 99)
            {
                // Lets the writer and the server run; the condition is what is waited for.
                await Task.Yield();
            }
        }

        Assert.True(done(), $"100,000 publishes did not bring {what}");
    }

    /// <summary>Makes <paramref name="bridge"/> stop reading at the first publish until the returned source is set; optionally it answers calls with "pong".</summary>
    private static TaskCompletionSource<bool> StopReadingAtTheFirstPublish(LoopbackBridge bridge, bool answerCalls = false)
    {
        var reading = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        bridge.OnText = async (connection, text) =>
        {
            using JsonDocument message = JsonDocument.Parse(text);
            string? op = message.RootElement.GetProperty("op").GetString();
            if (op == "publish")
            {
                await reading.Task.ConfigureAwait(false);
            }
            else if (op == "call_service" && answerCalls)
            {
                string id = message.RootElement.GetProperty("id").GetString()!;
                string service = message.RootElement.GetProperty("service").GetString()!;
                await connection.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id, service, values = new { data = "pong" }, result = true })).ConfigureAwait(false);
            }
        };
        return reading;
    }

    /// <summary>A socket whose transport can be held (see <see cref="GatedProtocol"/>), on a bridge, with one advertisement.</summary>
    private sealed class HeldSession : IAsyncDisposable
    {
        private HeldSession(LoopbackBridge bridge, GatedProtocol gated, RosSocket socket, string publication)
        {
            Bridge = bridge;
            Gated = gated;
            Socket = socket;
            Publication = publication;
        }

        public LoopbackBridge Bridge { get; }

        public GatedProtocol Gated { get; }

        public RosSocket Socket { get; }

        public string Publication { get; }

        /// <summary>The number the next publish carries.</summary>
        public int Next { get; set; }

        public static async Task<HeldSession> StartAsync(ITestOutputHelper output, Func<RosSocketOptions, RosSocketOptions> adjust)
        {
            LoopbackBridge bridge = await LoopbackBridge.StartAsync();
            var gated = new GatedProtocol(new WebSocketNetProtocol(bridge.Uri));
            var socket = new RosSocket(gated, adjust(TestTransports.Options("microsoft", output) with { MaxQueuedPublishBytes = QueueBound }));
            await socket.ConnectAsync().WaitAsync(Bound);
            string publication = socket.Advertise<Std.String>(UniqueName.For("/held"));
            await bridge.WaitForOpAsync("advertise");
            return new HeldSession(bridge, gated, socket, publication);
        }

        /// <summary>Holds the transport, so the writer is held sending the first publish; then publishes until one has to wait, and returns it, still waiting.</summary>
        public async Task<Task> FillUntilOneWaitsAsync()
        {
            int sendsBefore = Gated.Sends;
            Gated.Hold();
            await Socket.PublishAsync(Publication, Text(Next++));
            await Poll.UntilAsync(() => Gated.Sends > sendsBefore, "the writer to be held in a send");
            // From here on nothing makes room.
            for (int accepted = 0; accepted < 10_000; accepted++)
            {
                ValueTask publish = Socket.PublishAsync(Publication, Text(Next++));
                if (!publish.IsCompleted)
                {
                    // Today's PublishAsync completes only once written, so with the writer held not one would.
                    Assert.True(accepted >= (QueueBound / Size) - 2, $"only {accepted} publishes of {Size} bytes were accepted before one had to wait");
                    return publish.AsTask();
                }

                await publish;
            }

            throw new InvalidOperationException("10,000 publishes never filled the queue.");
        }

        /// <summary>Holds the transport, then queues droppable plain publishes, never waiting, until the first is dropped: the queue is full of them. Returns the count dropped so far.</summary>
        public async Task<long> FillWithPlainPublishesAsync()
        {
            int sendsBefore = Gated.Sends;
            Gated.Hold();
            await Socket.PublishAsync(Publication, Text(Next++));
            await Poll.UntilAsync(() => Gated.Sends > sendsBefore, "the writer to be held in a send");
            await PublishUntilAsync(() => Socket.PublishWaitingAtMost(Publication, Text(Next++), TimeSpan.Zero), () => Socket.DroppedPublishes > 0, "the queue to fill");
            return Socket.DroppedPublishes;
        }

        public async ValueTask DisposeAsync()
        {
            Gated.Release();
            await Socket.DisposeAsync();
            await Bridge.DisposeAsync();
        }
    }
}

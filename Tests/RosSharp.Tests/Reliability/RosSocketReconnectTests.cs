namespace RosSharp.Tests.Reliability;

extern alias ros2;

using System;
using System.Collections.Generic;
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
using Ros2 = ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using Ros2Status = ros2::RosSharp.RosBridgeClient.Actionlib.ActionStatus;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>A socket with reconnect on, against a scripted bridge that drops, stops and restarts.</summary>
[TestKind(Kind.Integration)]
public class RosSocketReconnectTests : LoopbackSocketTest
{
    private static readonly ReconnectOptions Fast = ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(20), MaxDelay = TimeSpan.FromMilliseconds(200) };

    public RosSocketReconnectTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task After_a_restart_every_announcement_is_sent_again_before_the_publishes_queued_meanwhile(string transport)
    {
        LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        int port = bridge.Uri.Port;
        var states = new List<RosSocketState>();
        await using RosSocket socket = await ConnectAsync(bridge, Fast, transport);
        socket.StateChanged += (_, state) =>
        {
            lock (states)
            {
                states.Add(state);
            }
        };
        string topic = UniqueName.For("/chatter");
        string heard = UniqueName.For("/heard");
        string service = UniqueName.For("/service");
        string action = UniqueName.For("/action");
        string publication = socket.Advertise<Std.String>(topic);
        var received = new TaskCompletionSource<string>(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.Subscribe<Std.String>(heard, m => received.TrySetResult(m.data));
        socket.AdvertiseService<Std.String, Std.String>(service, (Std.String request, out Std.String response) =>
        {
            response = request;
            return true;
        });
        socket.AdvertiseAction<Fib.FibonacciGoal>(action, "action_tutorials_interfaces/action/Fibonacci", _ => { }, _ => { });
        await bridge.WaitForOpAsync("advertise_action");

        await bridge.DisposeAsync();
        // Held while the bridge is down, so that no other test's server gets the port and the socket's reconnect.
        PortHold hold = PortHold.Take(port);
        await Poll.UntilAsync(() => socket.State == RosSocketState.Reconnecting, "the socket to start reconnecting");
        Task[] queued = Enumerable.Range(1, 3).Select(n => socket.PublishAsync(publication, new Std.String { data = "queued " + n }).AsTask()).ToArray();
        hold.Dispose();
        await using LoopbackBridge restarted = await LoopbackBridge.StartAsync(port);
        await Task.WhenAll(queued).WaitAsync(Bound);
        await Poll.UntilAsync(() => restarted.CountOf("publish") == 3, "the queued publishes to arrive");

        string[] order = restarted.ReceivedMessages().Select(m => m.GetProperty("op").GetString()!).ToArray();
        Assert.Equal(new[] { "advertise", "subscribe", "advertise_service", "advertise_action", "publish", "publish", "publish" }, order);
        Assert.Equal(new[] { "queued 1", "queued 2", "queued 3" }, restarted.ReceivedOps("publish").Select(m => m.GetProperty("msg").GetProperty("data").GetString()).ToArray());
        Assert.Equal(RosSocketState.Connected, socket.State);
        await restarted.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic = heard, msg = new { data = "still subscribed" } }));
        Assert.Equal("still subscribed", await received.Task.WaitAsync(Bound));
        lock (states)
        {
            // Events are raised on the socket's event loop, so the first connect's Connected may
            // still reach the handler subscribed after it: what counts is what follows the drop.
            Assert.Equal(new[] { RosSocketState.Reconnecting, RosSocketState.Connected }, states.SkipWhile(s => s == RosSocketState.Connected).Take(2).ToArray());
        }
    }

    [Fact]
    public async Task A_send_stuck_past_its_token_when_the_server_closes_delays_the_reconnect_by_a_bound_and_a_warning_not_forever()
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        var gated = new GatedProtocol(TestTransports.Create("net", bridge.Uri)) { HeldSendsIgnoreCancellation = true };
        var lines = new System.Collections.Concurrent.ConcurrentQueue<string>();
        RosSocketOptions options = TestTransports.Options("microsoft", null) with { Reconnect = Fast, Log = RecordTo(lines) };
        await using var socket = new RosSocket(gated, options);
        await socket.ConnectAsync().WaitAsync(Bound);
        string publication = socket.Advertise<Std.String>(UniqueName.For("/chatter"));
        await bridge.WaitForOpAsync("advertise");
        try
        {
            // The writer is now in a send that no token ends, as in websocket-sharp's blocking send.
            gated.Hold();
            socket.Publish(publication, new Std.String { data = "stuck" });
            await Poll.UntilAsync(() => gated.Sends == 2, "the publish to be in its send");
            await bridge.CloseConnectionsAsync();

            await Poll.UntilAsync(() => bridge.Connections.Count == 2 && socket.State == RosSocketState.Connected, "the socket to reconnect", TimeSpan.FromSeconds(20));
            Assert.Contains(lines, l => l.Contains("did not stop within 6 s; reconnecting without waiting for it", StringComparison.Ordinal));
        }
        finally
        {
            gated.Release();
        }
    }

    [Fact]
    public async Task Publishing_while_reconnecting_in_refuse_mode_throws_RosConnectionException()
    {
        LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync(bridge, Fast with { WhileReconnecting = PublishWhileReconnecting.Refuse });
        string publication = socket.Advertise<Std.String>(UniqueName.For("/chatter"));
        await bridge.WaitForOpAsync("advertise");

        await bridge.DisposeAsync();
        await Poll.UntilAsync(() => socket.State == RosSocketState.Reconnecting, "the socket to start reconnecting");

        var error = Assert.Throws<RosConnectionException>(() => socket.Publish(publication, new Std.String { data = "refused" }));
        Assert.Contains("reconnecting", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public async Task Publishing_beyond_the_queue_limit_while_reconnecting_throws_and_what_was_queued_is_still_delivered()
    {
        LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        int port = bridge.Uri.Port;
        await using RosSocket socket = await ConnectAsync(bridge, Fast with { MaxQueuedPublishes = 2 });
        string publication = socket.Advertise<Std.String>(UniqueName.For("/chatter"));
        await bridge.WaitForOpAsync("advertise");
        await bridge.DisposeAsync();
        await Poll.UntilAsync(() => socket.State == RosSocketState.Reconnecting, "the socket to start reconnecting");

        Task first = socket.PublishAsync(publication, new Std.String { data = "1" }).AsTask();
        Task second = socket.PublishAsync(publication, new Std.String { data = "2" }).AsTask();
        var full = Assert.Throws<RosSendQueueFullException>(() => socket.Publish(publication, new Std.String { data = "3" }));

        Assert.Equal(2, full.Limit);
        await using LoopbackBridge restarted = await LoopbackBridge.StartAsync(port);
        await Task.WhenAll(first, second).WaitAsync(Bound);
        await Poll.UntilAsync(() => restarted.CountOf("publish") == 2, "both queued publishes to arrive");
    }

    [Fact]
    public async Task A_pending_call_fails_with_RosConnectionException_when_the_connection_drops()
    {
        LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync(bridge, Fast);
        Task<Std.String> call = socket.CallServiceAsync<Std.String, Std.String>(UniqueName.For("/silent"), new Std.String(), TimeSpan.FromSeconds(60));
        await bridge.WaitForOpAsync("call_service");

        bridge.AbortConnections();

        var error = await Assert.ThrowsAsync<RosConnectionException>(() => call.WaitAsync(Bound));
        Assert.Contains("connection was lost", error.Message, StringComparison.Ordinal);
        Assert.Equal(0, socket.PendingServiceCalls);
        await bridge.DisposeAsync();
    }

    [Fact]
    public async Task A_ROS_2_goal_in_flight_ends_aborted_saying_the_connection_was_lost_and_ConnectionLost_is_raised()
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync(bridge, Fast);
        var lost = new TaskCompletionSource<RosConnectionException>(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.ConnectionLost += (_, e) => lost.TrySetResult(e);
        var result = new TaskCompletionSource<ActionResultReceived<Fib.FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.SendActionGoal<Fib.FibonacciGoal, Fib.FibonacciFeedback, Fib.FibonacciResult>(
            UniqueName.For("/fibonacci"), "action_tutorials_interfaces/action/Fibonacci", new Fib.FibonacciGoal { order = 3 }, null, r => result.TrySetResult(r));
        await bridge.WaitForOpAsync("send_action_goal");

        bridge.AbortConnections();

        ActionResultReceived<Fib.FibonacciResult> ended = await result.Task.WaitAsync(Bound);
        Assert.Equal(RosSocket.ActionStatusAborted, ended.Status);
        Assert.Contains("connection was lost", ended.Error, StringComparison.Ordinal);
        await lost.Task.WaitAsync(Bound);
        Assert.Equal(0, socket.PendingActionGoals);
        await Poll.UntilAsync(() => bridge.Connections.Count == 2 && socket.State == RosSocketState.Connected, "the socket to reconnect");
    }

    [Fact]
    public async Task A_ROS_2_action_server_ends_the_goals_it_runs_when_its_connection_drops_and_takes_new_ones_after()
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync(bridge, Fast);
        string action = UniqueName.For("/fibonacci");
        var ended = new TaskCompletionSource<Ros2Status>(TaskCreationOptions.RunContinuationsAsynchronously);
        int goals = 0;
        await using var server = new Ros2.ActionServer<Fib.FibonacciGoal, Fib.FibonacciFeedback, Fib.FibonacciResult>(
            socket,
            action,
            async goal =>
            {
                if (Interlocked.Increment(ref goals) == 1)
                {
                    _ = goal.Completion.ContinueWith(t => ended.TrySetResult(t.Result), TaskScheduler.Default);
                    await Task.Delay(Timeout.Infinite, goal.CancellationToken);
                }

                return new Fib.FibonacciResult { sequence = new[] { 0, 1 } };
            });
        server.Start();
        await bridge.WaitForOpAsync("advertise_action");
        string goalJson = LoopbackBridge.ToJson(new { op = "send_action_goal", id = "action_goal:" + action + ":1", action, action_type = "action_tutorials_interfaces/action/Fibonacci", args = new { order = 1 }, feedback = true });
        await bridge.SendAsync(goalJson);
        await Poll.UntilAsync(() => server.ActiveGoals == 1, "the server to take the goal");

        bridge.AbortConnections();

        // Ended here as aborted: the end is decided before the goal's token fires.
        Assert.Equal(Ros2Status.STATUS_ABORTED, await ended.Task.WaitAsync(Bound));
        await Poll.UntilAsync(() => server.ActiveGoals == 0, "the goal to be forgotten");
        await Poll.UntilAsync(() => bridge.Connections.Count == 2 && bridge.CountOf("advertise_action") == 2, "the action to be advertised again");
        await bridge.Connections[1].SendAsync(goalJson.Replace(":1\"", ":2\"", StringComparison.Ordinal));
        JsonElement result = await bridge.WaitForOpAsync("action_result", m => m.GetProperty("status").GetInt32() == 4);
        Assert.Equal("action_goal:" + action + ":2", result.GetProperty("id").GetString());
    }

    [Fact]
    public async Task A_connection_cut_in_the_middle_of_a_5_MB_message_is_reopened_and_the_subscription_works()
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync(bridge, Fast);
        string topic = UniqueName.For("/big");
        var received = new TaskCompletionSource<string>(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.Subscribe<Std.String>(topic, m => received.TrySetResult(m.data));
        LoopbackConnection first = await bridge.WaitForConnectionAsync();
        await bridge.WaitForOpAsync("subscribe");

        await first.SendHalfThenAbortAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = new string('x', 5 * 1024 * 1024) } }));
        await Poll.UntilAsync(() => bridge.Connections.Count == 2 && bridge.CountOf("subscribe") == 2, "the socket to reconnect and subscribe again");
        await bridge.Connections[1].SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "whole" } }));

        Assert.Equal("whole", await received.Task.WaitAsync(Bound));
        Assert.Equal(RosSocketState.Connected, socket.State);
    }

    [Fact]
    public async Task A_socket_closed_by_its_user_never_reconnects()
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        RosSocket socket = await ConnectAsync(bridge, Fast);
        await bridge.WaitForConnectionAsync();

        await socket.CloseAsync().WaitAsync(Bound);
        await socket.Completion.WaitAsync(Bound);

        Assert.Equal(RosSocketState.Closed, socket.State);
        Assert.Single(bridge.Connections);
    }

    [Fact]
    public async Task A_socket_that_runs_out_of_attempts_closes_saying_it_gave_up()
    {
        LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await ConnectAsync(bridge, Fast with { MaxAttempts = 2 });
        await bridge.WaitForConnectionAsync();

        await bridge.DisposeAsync();

        await socket.Completion.WaitAsync(Bound);
        Assert.Equal(RosSocketState.Closed, socket.State);
        Assert.Contains("gave up reconnecting after 2 attempt(s)", socket.CloseReason?.Message, StringComparison.Ordinal);
    }

    private async Task<RosSocket> ConnectAsync(LoopbackBridge bridge, ReconnectOptions reconnect, string transport = "net") =>
        await TestTransports.ConnectAsync(transport, "microsoft", bridge.Uri, Output, o => o with { Reconnect = reconnect });
}

namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using M = RosSharp.RosBridgeClient.MessageTypes;
using M2 = ros2::RosSharp.RosBridgeClient.MessageTypes;

/// <summary>Opening and losing the connection, on both transports, against real sockets.</summary>
[TestKind(Kind.Integration)]
public class RosSocketConnectionTests : LoopbackSocketTest
{
    public RosSocketConnectionTests(ITestOutputHelper output)
        : base(output)
    {
    }

    public static TheoryData<string, string> TransportsAndEndings()
    {
        var data = new TheoryData<string, string>();
        foreach (string transport in TestTransports.Names)
        {
            data.Add(transport, "abort");
            data.Add(transport, "close");
            data.Add(transport, "stop");
        }

        return data;
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task Connecting_to_a_closed_port_fails_naming_the_address_and_connection_refused(string transport)
    {
        Uri uri = SilentTcpServer.ClosedPortUri();
        await using var socket = new RosSocket(TestTransports.Create(transport, uri), TestTransports.Options("microsoft", Output));

        var error = await Assert.ThrowsAsync<RosConnectionException>(() => socket.ConnectAsync().WaitAsync(Bound));

        Assert.Contains(uri.ToString(), error.Message, StringComparison.Ordinal);
        Assert.Contains("connection refused", error.Message, StringComparison.Ordinal);
        Assert.Equal(RosSocketState.Closed, socket.State);
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task ConnectAsync_gives_up_when_the_connect_timeout_has_passed(string transport)
    {
        using var server = new SilentTcpServer();
        TimeSpan timeout = TimeSpan.FromMilliseconds(300);
        await using var socket = new RosSocket(TestTransports.Create(transport, server.Uri), TestTransports.Options("microsoft", Output) with { ConnectTimeout = timeout });
        var clock = Stopwatch.StartNew();

        var error = await Assert.ThrowsAsync<RosConnectionException>(() => socket.ConnectAsync().WaitAsync(Bound));

        Assert.Contains("timed out", error.Message, StringComparison.Ordinal);
        Assert.Contains(server.Uri.ToString(), error.Message, StringComparison.Ordinal);
        Assert.InRange(clock.Elapsed, timeout - TimeSpan.FromMilliseconds(50), TimeSpan.FromSeconds(5));
        Assert.Equal(RosSocketState.Closed, socket.State);
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task Closing_the_socket_while_it_connects_ends_the_attempt_and_it_never_opens(string transport)
    {
        using var server = new SilentTcpServer();
        var states = new List<RosSocketState>();
        var socket = new RosSocket(TestTransports.Create(transport, server.Uri), TestTransports.Options("microsoft", Output));
        socket.StateChanged += (_, state) =>
        {
            lock (states)
            {
                states.Add(state);
            }
        };
        Task connect = socket.ConnectAsync();
        await Poll.UntilAsync(() => socket.State == RosSocketState.Connecting, "the socket to start connecting");

        await socket.CloseAsync().WaitAsync(Bound);

        var error = await Assert.ThrowsAsync<RosConnectionException>(() => connect.WaitAsync(Bound));
        Assert.Contains("closed while connecting", error.Message, StringComparison.Ordinal);
        await Poll.UntilAsync(() => Count(states) == 2, "two state changes");
        lock (states)
        {
            Assert.Equal(new[] { RosSocketState.Connecting, RosSocketState.Closed }, states);
        }
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task StateChanged_reports_connecting_connected_and_closed_in_that_order(string transport)
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        var states = new List<RosSocketState>();
        var socket = new RosSocket(TestTransports.Create(transport, bridge.Uri), TestTransports.Options("microsoft", Output));
        socket.StateChanged += (_, state) =>
        {
            lock (states)
            {
                states.Add(state);
            }
        };

        await socket.ConnectAsync().WaitAsync(Bound);
        await socket.CloseAsync().WaitAsync(Bound);
        await Poll.UntilAsync(() => Count(states) == 3, "three state changes");

        lock (states)
        {
            Assert.Equal(new[] { RosSocketState.Connecting, RosSocketState.Connected, RosSocketState.Closed }, states);
        }

        Assert.Equal(RosSocketState.Closed, socket.State);
    }

    [Theory]
    [MemberData(nameof(TransportsAndEndings))]
    public async Task Losing_the_server_fails_pending_calls_and_ends_sent_goals_as_aborted(string transport, string ending)
    {
        LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await TestTransports.ConnectAsync(transport, "microsoft", bridge.Uri, Output);
        var result = new TaskCompletionSource<ActionResultReceived<M2.ActionTutorialsInterfaces.FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);
        Task<M.Std.String> call = socket.CallServiceAsync<M.Std.String, M.Std.String>("/never_answered", new M.Std.String(), TimeSpan.FromSeconds(30));
        socket.SendActionGoal<M2.ActionTutorialsInterfaces.FibonacciGoal, M2.ActionTutorialsInterfaces.FibonacciFeedback, M2.ActionTutorialsInterfaces.FibonacciResult>(
            "/fibonacci", "action_tutorials_interfaces/action/Fibonacci", new M2.ActionTutorialsInterfaces.FibonacciGoal { order = 5 }, null, r => result.TrySetResult(r));
        await bridge.WaitForOpAsync("call_service");
        await bridge.WaitForOpAsync("send_action_goal");

        switch (ending)
        {
            case "abort":
                bridge.AbortConnections();
                break;
            case "close":
                await bridge.CloseConnectionsAsync().WaitAsync(Bound);
                break;
            default:
                await bridge.DisposeAsync();
                break;
        }

        var error = await Assert.ThrowsAsync<RosConnectionException>(() => call.WaitAsync(Bound));
        ActionResultReceived<M2.ActionTutorialsInterfaces.FibonacciResult> ended = await result.Task.WaitAsync(Bound);
        Assert.Equal(bridge.Uri, error.Uri);
        Assert.Equal(6, ended.Status);
        Assert.False(ended.Result);
        Assert.Null(ended.Values);
        Assert.False(string.IsNullOrEmpty(ended.Error));
        Assert.Equal(RosSocketState.Closed, socket.State);
        Assert.Equal(0, socket.PendingServiceCalls);
        Assert.Equal(0, socket.PendingActionGoals);
        await bridge.DisposeAsync();
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task Closing_the_socket_fails_pending_calls_and_later_sends(string transport)
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        RosSocket socket = await TestTransports.ConnectAsync(transport, "microsoft", bridge.Uri, Output);
        string advertisement = socket.Advertise<M.Std.String>("/closing_" + transport);
        Task<M.Std.String> call = socket.CallServiceAsync<M.Std.String, M.Std.String>("/never_answered", new M.Std.String());
        await bridge.WaitForOpAsync("call_service");

        await socket.CloseAsync().WaitAsync(Bound);

        await Assert.ThrowsAsync<RosConnectionException>(() => call.WaitAsync(Bound));
        Assert.Throws<RosConnectionException>(() => socket.Publish(advertisement, new M.Std.String()));
        await Assert.ThrowsAsync<RosConnectionException>(() => socket.ConnectAsync().WaitAsync(Bound));
        await socket.Completion.WaitAsync(Bound);
        Assert.Null(socket.CloseReason);
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task A_close_we_asked_for_is_not_reported_as_a_lost_connection(string transport)
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        var lines = new System.Collections.Concurrent.ConcurrentQueue<string>();
        // The transport holds its close handshake until the server's answer has ended the
        // stream, so the receive loop always sees the end before the socket has marked itself closed.
        var protocol = new HandshakeAwaitingProtocol(TestTransports.Create(transport, bridge.Uri));
        var socket = new RosSocket(protocol, TestTransports.Options("microsoft", Output) with { Log = lines.Enqueue });
        await socket.ConnectAsync().WaitAsync(Bound);
        Task<M.Std.String> call = socket.CallServiceAsync<M.Std.String, M.Std.String>("/never_answered", new M.Std.String());
        await bridge.WaitForOpAsync("call_service");

        await socket.CloseAsync().WaitAsync(Bound);

        var error = await Assert.ThrowsAsync<RosConnectionException>(() => call.WaitAsync(Bound));
        Assert.True(protocol.StreamEndedBeforeCloseReturned);
        Assert.Null(socket.CloseReason);
        Assert.Contains("the socket was closed", error.Message, StringComparison.Ordinal);
        Assert.DoesNotContain(lines, line => line.Contains("closed by the server", StringComparison.Ordinal));
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task Messages_sent_before_the_connection_opens_wait_for_it_and_go_out_in_order(string transport)
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        string topic = UniqueName.For("/early");

        // ROS#'s way: the constructor starts connecting, and the program publishes at once.
        await using var socket = new RosSocket(TestTransports.Create(transport, bridge.Uri), SerializerEnum.Newtonsoft_JSON);
        string advertisement = socket.Advertise<M.Std.String>(topic);
        Task[] sent = Enumerable.Range(0, 50).Select(i => socket.PublishAsync(advertisement, new M.Std.String { data = i.ToString() }).AsTask()).ToArray();
        await Task.WhenAll(sent).WaitAsync(Bound);
        await Poll.UntilAsync(() => bridge.CountOf("publish") == 50, "the early publishes");

        Assert.Equal("advertise", bridge.ReceivedMessages()[0].GetProperty("op").GetString());
        Assert.Equal(Enumerable.Range(0, 50).Select(i => i.ToString()), bridge.ReceivedOps("publish").Select(m => m.GetProperty("msg").GetProperty("data").GetString()));
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task Messages_queued_for_a_connection_that_fails_fail_too(string transport)
    {
        Uri uri = SilentTcpServer.ClosedPortUri();
        await using var socket = new RosSocket(TestTransports.Create(transport, uri), TestTransports.Options("microsoft", Output));
        string advertisement = socket.Advertise<M.Std.String>(UniqueName.For("/doomed"));
        // A publish completes once queued, so the call is what reports the failure; later publishes are refused.
        await socket.PublishAsync(advertisement, new M.Std.String { data = "never sent" });
        Task<M.Std.String> call = socket.CallServiceAsync<M.Std.String, M.Std.String>(UniqueName.For("/doomed"), new M.Std.String());

        await Assert.ThrowsAsync<RosConnectionException>(() => socket.ConnectAsync().WaitAsync(Bound));

        var error = await Assert.ThrowsAsync<RosConnectionException>(() => call.WaitAsync(Bound));
        Assert.Contains("connection refused", error.Message, StringComparison.Ordinal);
        var refused = Assert.Throws<RosConnectionException>(() => socket.Publish(advertisement, new M.Std.String { data = "too late" }));
        Assert.Contains("connection refused", refused.Message, StringComparison.Ordinal);
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task Close_sends_everything_queued_before_it_closes(string transport)
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        RosSocket socket = await TestTransports.ConnectAsync(transport, "microsoft", bridge.Uri, Output);
        string advertisement = socket.Advertise<M.Std.String>(UniqueName.For("/last_words"));
        for (int i = 0; i < 1000; i++)
        {
            socket.Publish(advertisement, new M.Std.String { data = i.ToString() });
        }

        await Task.Run(() => socket.Close()).WaitAsync(Bound);
        await bridge.Connections[0].Ended.WaitAsync(Bound);

        Assert.Equal(RosSocketState.Closed, socket.State);
        Assert.Equal(1000, bridge.CountOf("publish"));
        Assert.Equal("999", bridge.ReceivedOps("publish")[^1].GetProperty("msg").GetProperty("data").GetString());
    }

    private static int Count(List<RosSocketState> states)
    {
        lock (states)
        {
            return states.Count;
        }
    }

    /// <summary>A transport whose close returns only after its receive has seen the end of the stream.</summary>
    private sealed class HandshakeAwaitingProtocol : RosSharp.RosBridgeClient.Protocols.IProtocol
    {
        private readonly RosSharp.RosBridgeClient.Protocols.IProtocol inner;
        private readonly TaskCompletionSource<bool> streamEnded = new(TaskCreationOptions.RunContinuationsAsynchronously);

        public HandshakeAwaitingProtocol(RosSharp.RosBridgeClient.Protocols.IProtocol inner)
        {
            this.inner = inner;
        }

        public bool StreamEndedBeforeCloseReturned { get; private set; }

        public Uri Uri => inner.Uri;

        public bool IsAlive => inner.IsAlive;

        public Task ConnectAsync(System.Threading.CancellationToken cancellationToken) => inner.ConnectAsync(cancellationToken);

        public Task SendAsync(ReadOnlyMemory<byte> utf8Text, System.Threading.CancellationToken cancellationToken) => inner.SendAsync(utf8Text, cancellationToken);

        public async Task<byte[]?> ReceiveAsync(System.Threading.CancellationToken cancellationToken)
        {
            byte[]? message = await inner.ReceiveAsync(cancellationToken);
            if (message is null)
            {
                streamEnded.TrySetResult(true);
            }

            return message;
        }

        public async Task CloseAsync(System.Threading.CancellationToken cancellationToken)
        {
            await inner.CloseAsync(cancellationToken);
            StreamEndedBeforeCloseReturned = await Task.WhenAny(streamEnded.Task, Task.Delay(Bound, cancellationToken)) == streamEnded.Task;
        }

        public ValueTask DisposeAsync() => inner.DisposeAsync();
    }
}

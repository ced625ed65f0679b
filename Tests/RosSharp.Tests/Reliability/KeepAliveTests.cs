namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// <see cref="RosSocketOptions.KeepAlive"/>: a server that completes the handshake and then sends
/// nothing, nor answers pings or probes, is declared lost; a live one, busy or idle, is not.
/// </summary>
[TestKind(Kind.Integration)]
public class KeepAliveTests : LoopbackSocketTest
{
    private static readonly KeepAliveOptions Quick = new() { Interval = TimeSpan.FromMilliseconds(300), Timeout = TimeSpan.FromMilliseconds(600) };

    public KeepAliveTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task A_server_silent_after_the_handshake_closes_the_socket_saying_it_was_silent(string transport)
    {
        using var server = new SilentTcpServer(answerHandshake: true);
        var watch = Stopwatch.StartNew();
        await using RosSocket socket = await TestTransports.ConnectAsync(transport, "microsoft", server.Uri, Output, o => o with { KeepAlive = Quick });

        await socket.Completion.WaitAsync(Bound);

        Assert.True(watch.Elapsed >= Quick.Interval + Quick.Timeout, $"declared lost after only {watch.Elapsed}");
        RosConnectionException reason = Assert.IsType<RosConnectionException>(socket.CloseReason);
        Assert.Contains("the server was silent for", reason.Message, StringComparison.Ordinal);
        Assert.Equal(RosSocketState.Closed, socket.State);
        await Assert.ThrowsAsync<RosConnectionException>(() => socket.CallServiceAsync<Std.String, Std.String>("/any", new Std.String()));
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task With_reconnect_on_a_silent_server_raises_ConnectionLost_and_is_connected_to_again(string transport)
    {
        using var server = new SilentTcpServer(answerHandshake: true);
        var lost = new TaskCompletionSource<RosConnectionException>(TaskCreationOptions.RunContinuationsAsynchronously);
        await using RosSocket socket = await TestTransports.ConnectAsync(transport, "microsoft", server.Uri, Output, o => o with
        {
            KeepAlive = Quick,
            Reconnect = ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(20) },
        });
        socket.ConnectionLost += (_, e) => lost.TrySetResult(e);
        Task<Std.String> pending = socket.CallServiceAsync<Std.String, Std.String>(UniqueName.For("/never_answered"), new Std.String(), TimeSpan.FromSeconds(30));

        RosConnectionException reason = await lost.Task.WaitAsync(Bound);

        Assert.Contains("the server was silent for", reason.Message, StringComparison.Ordinal);
        // The existing lost path: calls in flight fail at once rather than at their own timeout.
        RosConnectionException failed = await Assert.ThrowsAsync<RosConnectionException>(() => pending.WaitAsync(Bound));
        Assert.Contains("silent", failed.Message, StringComparison.Ordinal);
        await Poll.UntilAsync(() => server.AcceptedCount >= 2, "the socket to connect to the server again", Bound);
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task An_idle_live_bridge_answers_probe_after_probe_and_stays_connected(string transport)
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 }, CancellationToken.None);
        var protocol = new CountingProtocol(TestTransports.Create(transport, bridge.Uri), "/rossharp/ping/");
        var states = new List<RosSocketState>();
        await using var socket = new RosSocket(protocol, TestTransports.Options("microsoft", Output) with
        {
            KeepAlive = new KeepAliveOptions { Interval = TimeSpan.FromMilliseconds(150), Timeout = TimeSpan.FromMilliseconds(300) },
        });
        socket.StateChanged += (_, state) =>
        {
            lock (states)
            {
                states.Add(state);
            }
        };
        await socket.ConnectAsync().WaitAsync(Bound);

        // Each probe is sent only after the answer to the one before has ended a silence, so
        // five probes mean five silences, each answered well inside the timeout.
        await Poll.UntilAsync(() => protocol.SentCounted >= 5, "five probes", Bound);

        Assert.Equal(RosSocketState.Connected, socket.State);
        Assert.Null(socket.CloseReason);
        Assert.True(protocol.Received >= 4, $"only {protocol.Received} answers to {protocol.SentCounted} probes");
        lock (states)
        {
            Assert.DoesNotContain(RosSocketState.Reconnecting, states);
            Assert.DoesNotContain(RosSocketState.Closed, states);
        }
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task A_bridge_busy_sending_is_never_probed_nor_declared_lost(string transport)
    {
        LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using var _ = bridge;
        var protocol = new CountingProtocol(TestTransports.Create(transport, bridge.Uri), "/rossharp/ping/");
        await using var socket = new RosSocket(protocol, TestTransports.Options("microsoft", Output) with
        {
            // An interval far above the traffic's 50 ms spacing: a probe would take a whole second
            // without a frame, which a loaded two-core machine does not make of 50 ms.
            KeepAlive = new KeepAliveOptions { Interval = TimeSpan.FromSeconds(1), Timeout = TimeSpan.FromSeconds(1) },
        });
        await socket.ConnectAsync().WaitAsync(Bound);
        string topic = UniqueName.For("/busy");
        int heard = 0;
        socket.Subscribe<Std.String>(topic, _ => Interlocked.Increment(ref heard));
        await bridge.WaitForOpAsync("subscribe");
        string message = LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "alive" } });

        // Sixty messages 50 ms apart span three seconds: three intervals, none of them silent.
        var watch = Stopwatch.StartNew();
        for (int n = 0; n < 60; n++)
        {
            await bridge.SendAsync(message);
            await Task.Delay(TimeSpan.FromMilliseconds(50));
        }

        await Poll.UntilAsync(() => Volatile.Read(ref heard) == 60, "every message to arrive", Bound);
        Assert.True(watch.Elapsed >= TimeSpan.FromMilliseconds(2900), $"the traffic lasted only {watch.Elapsed}");
        Assert.Equal(0, protocol.SentCounted);
        Assert.Equal(RosSocketState.Connected, socket.State);
    }

    [Fact]
    public async Task Off_a_silent_server_leaves_the_socket_connected()
    {
        using var server = new SilentTcpServer(answerHandshake: true);
        var protocol = new CountingProtocol(TestTransports.Create("net", server.Uri), "/rossharp/ping/");
        await using var socket = new RosSocket(protocol, TestTransports.Options("microsoft", Output) with { KeepAlive = KeepAliveOptions.Off });
        await socket.ConnectAsync().WaitAsync(Bound);

        // A call's own timeout is the only thing that fires: well past what Quick would allow.
        await Assert.ThrowsAsync<RosTimeoutException>(() => socket.CallServiceAsync<Std.String, Std.String>("/any", new Std.String(), TimeSpan.FromSeconds(1.2)));

        Assert.Equal(RosSocketState.Connected, socket.State);
        Assert.Equal(0, protocol.SentCounted);
    }
}

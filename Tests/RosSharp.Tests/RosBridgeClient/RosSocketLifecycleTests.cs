namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;

/// <summary>
/// The lifecycle's waits all end: a connect whose transport ignores its token still times out, and
/// a close or dispose while connecting or reconnecting returns at once.
/// </summary>
[TestKind(Kind.Integration)]
public class RosSocketLifecycleTests : LoopbackSocketTest
{
    public RosSocketLifecycleTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Fact]
    public async Task Closing_while_the_socket_waits_to_reconnect_returns_at_once_and_it_never_reconnects()
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        RosSocket socket = await TestTransports.ConnectAsync("net", "microsoft", bridge.Uri, Output, o => o with { Reconnect = ReconnectOptions.On with { InitialDelay = TimeSpan.FromHours(1), MaxDelay = TimeSpan.FromHours(1), Jitter = 0 } });
        await bridge.WaitForConnectionAsync();

        bridge.AbortConnections();
        await Poll.UntilAsync(() => socket.State == RosSocketState.Reconnecting, "the socket to start reconnecting");
        await socket.CloseAsync().WaitAsync(Bound);

        Assert.Equal(RosSocketState.Closed, socket.State);
        Assert.True(socket.Completion.IsCompleted);
        Assert.Single(bridge.Connections);
    }

    [Fact]
    public async Task Closing_while_a_reconnect_attempt_hangs_in_a_transport_that_ignores_cancellation_returns_at_once()
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        var transport = new StuckConnectProtocol(new WebSocketNetProtocol(bridge.Uri), stuckFrom: 2);
        var socket = new RosSocket(transport, TestTransports.Options("microsoft", Output) with
        {
            ConnectTimeout = TimeSpan.FromHours(1),
            Reconnect = ReconnectOptions.On with { InitialDelay = TimeSpan.Zero },
        });
        await socket.ConnectAsync().WaitAsync(Bound);
        await bridge.WaitForConnectionAsync();

        bridge.AbortConnections();
        await Poll.UntilAsync(() => transport.Connects == 2, "the reconnect attempt to start");
        await socket.CloseAsync().WaitAsync(Bound);

        Assert.Equal(RosSocketState.Closed, socket.State);
        Assert.Null(socket.CloseReason);
        var error = await Assert.ThrowsAsync<RosConnectionException>(() => socket.PingAsync());
        Assert.Contains("closed", error.Message, StringComparison.Ordinal);
    }

    /// <summary>A transport whose connects from the <c>stuckFrom</c>-th on never end, whatever their token says; <see cref="RosSocketHungConnectTests"/> uses it too.</summary>
    internal sealed class StuckConnectProtocol : IProtocol
    {
        private readonly IProtocol? inner;
        private readonly int stuckFrom;
        private int connects;

        public StuckConnectProtocol(IProtocol? inner, int stuckFrom)
        {
            this.inner = inner;
            this.stuckFrom = stuckFrom;
        }

        public int Connects => Volatile.Read(ref connects);

        public Uri Uri => inner?.Uri ?? new Uri("ws://127.0.0.1:9/");

        public bool IsAlive => inner?.IsAlive ?? false;

        public Task ConnectAsync(CancellationToken cancellationToken) =>
            Interlocked.Increment(ref connects) >= stuckFrom ? new TaskCompletionSource<bool>().Task : inner!.ConnectAsync(cancellationToken);

        public Task SendAsync(ReadOnlyMemory<byte> utf8Text, CancellationToken cancellationToken) => inner!.SendAsync(utf8Text, cancellationToken);

        public Task<byte[]?> ReceiveAsync(CancellationToken cancellationToken) => inner!.ReceiveAsync(cancellationToken);

        public Task CloseAsync(CancellationToken cancellationToken) => inner?.CloseAsync(cancellationToken) ?? Task.CompletedTask;

        public ValueTask DisposeAsync() => inner?.DisposeAsync() ?? default;
    }
}

namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using static RosSharp.Tests.RosBridgeClient.RosSocketLifecycleTests;

/// <summary>
/// A connect that never ends in the transport still ends for the socket: it times out, or a
/// dispose ends it at once. The transport is the test's own; nothing opens a connection.
/// </summary>
[TestKind(Kind.Unit)]
public class RosSocketHungConnectTests
{
    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);

    public RosSocketHungConnectTests(ITestOutputHelper output)
    {
        Output = output;
    }

    private ITestOutputHelper Output { get; }

    [Fact]
    public async Task A_connect_whose_transport_ignores_cancellation_still_times_out_and_says_so()
    {
        var transport = new StuckConnectProtocol(inner: null, stuckFrom: 1);
        await using var socket = new RosSocket(transport, TestTransports.Options("microsoft", Output) with { ConnectTimeout = TimeSpan.FromMilliseconds(200) });

        var error = await Assert.ThrowsAsync<RosConnectionException>(() => socket.ConnectAsync().WaitAsync(Bound));

        Assert.Contains("timed out after 0.2 s", error.Message, StringComparison.Ordinal);
        Assert.Equal(RosSocketState.Closed, socket.State);
    }

    [Fact]
    public async Task Disposing_the_socket_while_its_transport_hangs_connecting_returns_at_once_and_fails_the_connect()
    {
        var transport = new StuckConnectProtocol(inner: null, stuckFrom: 1);
        var socket = new RosSocket(transport, TestTransports.Options("microsoft", Output) with { ConnectTimeout = TimeSpan.FromHours(1) });
        Task connect = socket.ConnectAsync();
        await Poll.UntilAsync(() => transport.Connects == 1, "the transport to start connecting");

        await socket.DisposeAsync().AsTask().WaitAsync(Bound);

        var error = await Assert.ThrowsAsync<RosConnectionException>(() => connect.WaitAsync(Bound));
        Assert.Contains("closed while connecting", error.Message, StringComparison.Ordinal);
        Assert.Equal(RosSocketState.Closed, socket.State);
        Assert.True(socket.Completion.IsCompleted);
    }
}

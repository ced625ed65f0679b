namespace RosSharp.Tests.Bridge;

using System;
using System.Diagnostics;
using System.IO;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using Xunit;

[TestKind(Kind.Integration)]
public class BridgeLifetimeTests
{
    [Fact]
    public async Task Disposing_the_bridge_closes_its_clients_connections_promptly()
    {
        RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        await using RosSocket client = await BridgeClient.ConnectAsync(bridge.Uri);
        await client.CaughtUpAsync();
        Assert.Equal(1, bridge.ConnectionCount);
        var clock = Stopwatch.StartNew();

        await bridge.DisposeAsync();

        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(5), $"stopping took {clock.Elapsed}");
        await Wait.ForAsync(client.Completion, "the client to see the bridge close");
        Assert.Equal(RosSocketState.Closed, client.State);
    }

    [Fact]
    public async Task A_client_that_leaves_is_no_longer_counted()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await Wait.UntilAsync(() => bridge.ConnectionCount == 1, "the bridge counts the client");

        await client.DisposeAsync();

        await Wait.UntilAsync(() => bridge.ConnectionCount == 0, "the bridge forgets the client");
    }

    [Fact]
    public async Task A_port_in_use_fails_to_start_with_an_io_error()
    {
        await using RosBridgeServer first = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });

        await Assert.ThrowsAsync<IOException>(() => RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = first.Uri.Port }));
    }

    [Fact]
    public async Task A_host_that_is_not_an_address_is_refused()
    {
        var refused = await Assert.ThrowsAsync<ArgumentException>(() => RosBridgeServer.StartAsync(new RosBridgeServerOptions { Host = "example.invalid", Port = 0 }));

        Assert.Contains("example.invalid", refused.Message);
    }
}

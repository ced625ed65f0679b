namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Net;
using System.Net.Sockets;
using System.Net.WebSockets;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using Xunit;

/// <summary>
/// One address's connections that never send a byte count against that address from the moment
/// they are accepted, so they fill its share and not the bridge: clients from other addresses
/// still get in at once, and the connections past the share are closed at once.
/// </summary>
/// <remarks>All of 127.0.0.0/8 is loopback on Linux; the sockets bind their local end to pick the address the bridge sees.</remarks>
[TestKind(Kind.Integration)]
public class AddressFloodTests
{
    private const int PerAddress = 4;

    // PerAddress plus the room the bridge keeps to answer refused upgrades with a 429.
    private const int AcceptedPerAddress = PerAddress + 8;

    private static readonly IPAddress Flooder = IPAddress.Parse("127.0.0.1");
    private static readonly IPAddress Other = IPAddress.Parse("127.0.0.2");
    private static readonly IPAddress SecondFlooder = IPAddress.Parse("127.0.0.3");

    // Kestrel's timeouts far beyond any wait here, so a connection that ends did not time out;
    // its cap above one address's share, but below the flood, so without a per-address count at
    // accept the flood would fill it.
    private static readonly RosBridgeServerOptions Options = new()
    {
        Port = 0,
        MaxConnectionsPerAddress = PerAddress,
        MaxHttpConnections = AcceptedPerAddress + 4,
        KeepAliveTimeout = TimeSpan.FromMinutes(5),
        RequestHeadersTimeout = TimeSpan.FromMinutes(5),
        RepeatedWarningInterval = TimeSpan.FromMinutes(5),
    };

    [Fact]
    public async Task Silent_connections_from_one_address_past_its_share_are_closed_at_once_and_a_client_from_another_address_gets_in()
    {
        const int Flood = AcceptedPerAddress + 8;
        await using LoggedBridge bridge = await LoggedBridge.StartAsync(Options);
        var flood = await SilentConnection.OpenManyAsync(Flooder, bridge.Uri.Port, Flood);
        try
        {
            // The ones past the share end without a byte sent; the rest stay open.
            await Wait.UntilAsync(() => flood.Count(c => c.Ended.IsCompleted) == Flood - AcceptedPerAddress, $"{Flood - AcceptedPerAddress} of the flood's connections are closed");

            await using (RawClient other = await RawClient.ConnectFromAsync(bridge.Uri, Other))
            {
                Assert.Empty(await other.CaughtUpAsync());
            }

            Assert.Equal(Flood - AcceptedPerAddress, flood.Count(c => c.Ended.IsCompleted));
            Assert.Single(bridge.Warnings, line => line.Contains("Closed a connection from 127.0.0.1 as soon as it was accepted"));
            Assert.DoesNotContain(bridge.Warnings, line => line.Contains("127.0.0.2"));
        }
        finally
        {
            SilentConnection.CloseAll(flood);
        }

        // Once the flood's sockets are gone, its address is counted down to nothing and gets in again.
        Assert.True(await ConnectsSoonAsync(bridge.Uri), "127.0.0.1 did not get in again after its flood closed.");
    }

    [Fact]
    public async Task A_connection_past_its_address_share_is_closed_even_when_it_sends_an_upgrade_and_the_refusals_are_logged_once_per_address()
    {
        const int Flood = AcceptedPerAddress + 3;
        await using LoggedBridge bridge = await LoggedBridge.StartAsync(Options with { MaxHttpConnections = 64 });
        var first = await SilentConnection.OpenManyAsync(Flooder, bridge.Uri.Port, Flood);
        var second = await SilentConnection.OpenManyAsync(SecondFlooder, bridge.Uri.Port, Flood);
        try
        {
            await Wait.UntilAsync(() => first.Count(c => c.Ended.IsCompleted) == 3 && second.Count(c => c.Ended.IsCompleted) == 3, "three of each address's connections are closed");

            // A real client from a full address is closed too: its count is of connections, not WebSockets.
            await Assert.ThrowsAnyAsync<WebSocketException>(() => RawClient.ConnectAsync(bridge.Uri));

            Assert.Single(bridge.Warnings, line => line.Contains("Closed a connection from 127.0.0.1 as soon as it was accepted"));
            Assert.Single(bridge.Warnings, line => line.Contains("Closed a connection from 127.0.0.3 as soon as it was accepted"));
            Assert.Contains(bridge.Warnings, line => line.Contains($"already has {AcceptedPerAddress} TCP connections open"));
        }
        finally
        {
            SilentConnection.CloseAll(first);
            SilentConnection.CloseAll(second);
        }
    }

    [Fact]
    public async Task WebSockets_and_silent_connections_from_one_address_are_counted_together_from_accept_and_each_is_released_once_when_it_closes()
    {
        await using LoggedBridge bridge = await LoggedBridge.StartAsync(Options);
        int Accepted() => bridge.Server.AcceptedConnectionsFrom(Flooder);
        var clients = new List<RawClient>();
        List<SilentConnection> silent = [];
        try
        {
            for (int i = 0; i < PerAddress; i++)
            {
                clients.Add(await RawClient.ConnectAsync(bridge.Uri));
            }

            silent = await SilentConnection.OpenManyAsync(Flooder, bridge.Uri.Port, 2);
            await Wait.UntilAsync(() => Accepted() == PerAddress + 2, $"{PerAddress} WebSockets and 2 silent connections are counted");

            // An upgrade past the WebSocket share is answered with a 429 and, once its socket closes, counted out once.
            WebSocketException refused = await Assert.ThrowsAsync<WebSocketException>(() => RawClient.ConnectAsync(bridge.Uri));
            Assert.Contains("429", refused.Message);
            await Wait.UntilAsync(() => Accepted() == PerAddress + 2, "the refused upgrade is counted out");

            await clients[0].DisposeAsync();
            clients.RemoveAt(0);
            await Wait.UntilAsync(() => Accepted() == PerAddress + 1, "the closed WebSocket is counted out");
            SilentConnection.CloseAll(silent);
            await Wait.UntilAsync(() => Accepted() == PerAddress - 1, "the silent connections are counted out");

            // A barrier: the bridge has handled everything before, and nothing was counted out twice.
            foreach (RawClient client in clients)
            {
                Assert.Empty(await client.CaughtUpAsync());
            }

            Assert.Equal(PerAddress - 1, Accepted());
        }
        finally
        {
            SilentConnection.CloseAll(silent);
            foreach (RawClient client in clients)
            {
                await client.DisposeAsync();
            }
        }

        await Wait.UntilAsync(() => Accepted() == 0, "every connection from 127.0.0.1 is counted out");
    }

    // Whether a client from 127.0.0.1 gets in within a bounded time: the bridge counts a connection gone once it sees it closed.
    private static async Task<bool> ConnectsSoonAsync(Uri uri)
    {
        var clock = System.Diagnostics.Stopwatch.StartNew();
        while (clock.Elapsed < Wait.Default)
        {
            try
            {
                await using RawClient client = await RawClient.ConnectAsync(uri);
                return (await client.CaughtUpAsync()).Count == 0;
            }
            catch (WebSocketException)
            {
                await Task.Delay(20);
            }
        }

        return false;
    }

    /// <summary>A TCP connection from a chosen local address that never sends a byte, with a task that ends when the bridge closes it.</summary>
    private sealed class SilentConnection
    {
        private readonly Socket socket;

        private SilentConnection(Socket socket)
        {
            this.socket = socket;
            Ended = WaitForEndAsync(socket);
        }

        /// <summary>Completes when the bridge closes or resets the connection (or the test closes it).</summary>
        public Task Ended { get; }

        public static async Task<List<SilentConnection>> OpenManyAsync(IPAddress local, int port, int count)
        {
            var opened = new List<SilentConnection>();
            try
            {
                for (int i = 0; i < count; i++)
                {
                    var socket = new Socket(AddressFamily.InterNetwork, SocketType.Stream, ProtocolType.Tcp);
                    try
                    {
                        socket.Bind(new IPEndPoint(local, 0));
                        using var timeout = new CancellationTokenSource(Wait.Default);
                        await socket.ConnectAsync(new IPEndPoint(IPAddress.Loopback, port), timeout.Token);
                    }
                    catch
                    {
                        socket.Dispose();
                        throw;
                    }

                    opened.Add(new SilentConnection(socket));
                }

                return opened;
            }
            catch
            {
                CloseAll(opened);
                throw;
            }
        }

        public static void CloseAll(IEnumerable<SilentConnection> connections)
        {
            foreach (SilentConnection connection in connections)
            {
                connection.socket.Dispose();
            }
        }

        private static async Task WaitForEndAsync(Socket socket)
        {
            byte[] buffer = new byte[256];
            try
            {
                while (await socket.ReceiveAsync(buffer, SocketFlags.None) > 0)
                {
                }
            }
            catch (Exception e) when (e is SocketException or ObjectDisposedException)
            {
                // Reset by the bridge, or closed by the test: ended all the same.
            }
        }
    }
}

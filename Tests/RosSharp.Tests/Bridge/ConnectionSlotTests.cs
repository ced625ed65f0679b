namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Net;
using System.Net.Sockets;
using System.Net.WebSockets;
using System.Text;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using Xunit;

/// <summary>
/// A place at the bridge is not free to hold: unauthenticated sockets wait on slots of their own
/// and only until their deadline, idle ones can be timed out, one address gets a bounded share,
/// and Kestrel cuts off half-sent requests and caps the connections it keeps.
/// </summary>
[TestKind(Kind.Integration)]
public class ConnectionSlotTests
{
    private const string Secret = "a secret only the tests share";

    // A bridge that asks for auth, with a deadline no test here reaches unless it sets its own.
    private static readonly RosBridgeServerOptions WithAuthentication = new()
    {
        Port = 0,
        AuthenticationSecret = Secret,
        AuthenticationTimeout = TimeSpan.FromMinutes(1),
    };

    [Fact]
    public async Task Idle_unauthenticated_sockets_do_not_count_against_MaxClients_and_a_client_with_a_valid_auth_still_gets_in()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(WithAuthentication with { MaxClients = 4, MaxPendingAuthentications = 8 });
        var idle = new List<RawClient>();
        try
        {
            for (int i = 0; i < 4; i++)
            {
                idle.Add(await RawClient.ConnectAsync(bridge.Uri));
            }

            await Wait.UntilAsync(() => bridge.ConnectionCount == 4, "the bridge holds the four idle sockets");
            await using RawClient valid = await RawClient.ConnectAsync(bridge.Uri);
            await valid.SendAsync(Auth());

            Assert.Empty(await valid.CaughtUpAsync());
            Assert.Equal(5, bridge.ConnectionCount);
            Assert.Single(bridge.GetConnectionStatistics(), c => c.IsAuthenticated);
        }
        finally
        {
            foreach (RawClient client in idle)
            {
                await client.DisposeAsync();
            }
        }
    }

    [Fact]
    public async Task Past_MaxPendingAuthentications_the_next_unauthenticated_socket_is_refused_with_1013_and_a_log_line_and_a_freed_slot_is_reused()
    {
        await using LoggedBridge bridge = await LoggedBridge.StartAsync(WithAuthentication with { MaxPendingAuthentications = 2 });
        await using RawClient first = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient second = await RawClient.ConnectAsync(bridge.Uri);
        await Wait.UntilAsync(() => bridge.Server.ConnectionCount == 2, "the bridge holds both pending sockets");

        await using RawClient third = await RawClient.ConnectAsync(bridge.Uri);
        (WebSocketCloseStatus? status, string? reason, _) = await third.ClosedAsync();

        Assert.Equal((WebSocketCloseStatus)1013, status);
        Assert.Contains("waiting to authenticate: at most 2", reason);
        Assert.Contains(bridge.Warnings, line => line.Contains("2 connections already wait to authenticate"));

        // One that authenticates leaves the pending slots, so the next socket may wait in its place.
        await first.SendAsync(Auth());
        Assert.Empty(await first.CaughtUpAsync());
        await using RawClient fourth = await RawClient.ConnectAsync(bridge.Uri);
        await fourth.SendAsync(Auth());
        Assert.Empty(await fourth.CaughtUpAsync());
    }

    [Fact]
    public async Task A_client_that_authenticates_when_MaxClients_are_served_is_closed_with_1013_and_the_others_keep_working()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(WithAuthentication with { MaxClients = 1 });
        await using RawClient served = await RawClient.ConnectAsync(bridge.Uri);
        await served.SendAsync(Auth());
        Assert.Empty(await served.CaughtUpAsync());

        await using RawClient late = await RawClient.ConnectAsync(bridge.Uri);
        await late.SendAsync(Auth());
        (WebSocketCloseStatus? status, string? reason, _) = await late.ClosedAsync();

        Assert.Equal((WebSocketCloseStatus)1013, status);
        Assert.Contains("at most 1 clients", reason);
        Assert.Empty(await served.CaughtUpAsync());
        await Wait.UntilAsync(() => bridge.ConnectionCount == 1, "the refused client is gone");
    }

    [Fact]
    public async Task A_connection_that_does_not_authenticate_within_the_deadline_is_closed_with_the_reason_while_an_authenticated_one_stays()
    {
        await using LoggedBridge bridge = await LoggedBridge.StartAsync(WithAuthentication with { AuthenticationTimeout = TimeSpan.FromMilliseconds(500) });
        await using RawClient authenticated = await RawClient.ConnectAsync(bridge.Uri);
        await authenticated.SendAsync(Auth());
        Assert.Empty(await authenticated.CaughtUpAsync());

        await using RawClient silent = await RawClient.ConnectAsync(bridge.Uri);
        (WebSocketCloseStatus? status, string? reason, List<JsonElement> before) = await silent.ClosedAsync();

        Assert.Equal(WebSocketCloseStatus.PolicyViolation, status);
        Assert.Equal("authentication timeout: no valid 'auth' within 0.5 s", reason);
        Assert.Empty(before);
        Assert.Contains(bridge.Warnings, line => line.Contains("did not authenticate within 0.5 s"));
        await Wait.UntilAsync(() => bridge.Server.ConnectionCount == 1, "the silent connection is gone");
        Assert.Empty(await authenticated.CaughtUpAsync());
    }

    [Fact]
    public async Task A_connection_that_sends_nothing_for_the_idle_timeout_is_closed_and_an_active_one_is_not()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, IdleTimeout = TimeSpan.FromSeconds(2) });
        await using RawClient quiet = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient active = await RawClient.ConnectAsync(bridge.Uri);

        Task<(WebSocketCloseStatus? Status, string? Reason, List<JsonElement> Before)> closed = quiet.ClosedAsync();
        int probes = 0;
        while (!closed.IsCompleted)
        {
            // Each probe is a frame received, well inside the timeout, even on a loaded machine.
            Assert.Empty(await active.CaughtUpAsync());
            probes++;
            await Task.Delay(100);
        }

        (WebSocketCloseStatus? status, string? reason, _) = await closed;
        Assert.Equal(WebSocketCloseStatus.PolicyViolation, status);
        Assert.Equal("idle: nothing received for 2 s", reason);
        Assert.True(probes > 1, $"The active client sent only {probes} probes while the quiet one waited to be closed.");
        Assert.Empty(await active.CaughtUpAsync());
        await Wait.UntilAsync(() => bridge.ConnectionCount == 1, "the quiet connection is gone");
    }

    [Fact]
    public async Task Past_MaxConnectionsPerAddress_the_next_upgrade_from_that_address_gets_429_and_a_log_line_naming_it()
    {
        await using LoggedBridge bridge = await LoggedBridge.StartAsync(new RosBridgeServerOptions { Port = 0, MaxConnectionsPerAddress = 2 });
        await using RawClient first = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient second = await RawClient.ConnectAsync(bridge.Uri);

        WebSocketException refused = await Assert.ThrowsAsync<WebSocketException>(() => RawClient.ConnectAsync(bridge.Uri));

        Assert.Contains("429", refused.Message);
        Assert.Contains(bridge.Warnings, line => line.Contains("127.0.0.1 already has its maximum of 2 connections"));
        Assert.Empty(await first.CaughtUpAsync());
        Assert.Empty(await second.CaughtUpAsync());
        Assert.Equal(2, bridge.Server.ConnectionCount);

        await second.DisposeAsync();
        await Wait.UntilAsync(() => bridge.Server.ConnectionCount == 1, "the second client is gone");
        await using RawClient next = await RawClient.ConnectAsync(bridge.Uri);
        Assert.Empty(await next.CaughtUpAsync());
    }

    [Fact]
    public async Task A_half_sent_upgrade_request_is_cut_off_at_the_headers_timeout()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, RequestHeadersTimeout = TimeSpan.FromSeconds(1) });
        using var tcp = new TcpClient();
        await tcp.ConnectAsync(IPAddress.Loopback, bridge.Uri.Port);
        NetworkStream stream = tcp.GetStream();
        await stream.WriteAsync(Encoding.ASCII.GetBytes($"GET / HTTP/1.1\r\nHost: 127.0.0.1:{bridge.Uri.Port}\r\nUpgrade: websocket\r\n"));

        // Kestrel's own default would hold it 30 s; the wait ends well before that.
        await EndedAsync(stream, "the half-sent request to be cut off");
    }

    [Fact]
    public async Task A_connection_that_sends_nothing_is_cut_off_at_the_keep_alive_timeout()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, KeepAliveTimeout = TimeSpan.FromSeconds(1) });
        using var tcp = new TcpClient();
        await tcp.ConnectAsync(IPAddress.Loopback, bridge.Uri.Port);

        // Kestrel's own default would hold it 130 s.
        await EndedAsync(tcp.GetStream(), "the silent connection to be cut off");
    }

    [Fact]
    public async Task Past_MaxHttpConnections_Kestrel_closes_the_next_tcp_connection_at_once_and_websocket_clients_do_not_count()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxHttpConnections = 2, KeepAliveTimeout = TimeSpan.FromMinutes(5) });
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        using var first = new TcpClient();
        await first.ConnectAsync(IPAddress.Loopback, bridge.Uri.Port);
        using var second = new TcpClient();
        await second.ConnectAsync(IPAddress.Loopback, bridge.Uri.Port);

        using var third = new TcpClient();
        await third.ConnectAsync(IPAddress.Loopback, bridge.Uri.Port);
        await EndedAsync(third.GetStream(), "Kestrel to close the connection past its limit");

        first.Dispose();
        Assert.True(await ConnectsSoonAsync(bridge.Uri), "No new client got in after a connection left.");
        Assert.Empty(await client.CaughtUpAsync());
    }

    [Fact]
    public async Task Invalid_limits_are_refused_with_the_option_named()
    {
        foreach (RosBridgeServerOptions options in new[]
        {
            new RosBridgeServerOptions { Port = 0, AuthenticationTimeout = TimeSpan.Zero },
            new RosBridgeServerOptions { Port = 0, IdleTimeout = TimeSpan.FromSeconds(-1) },
            new RosBridgeServerOptions { Port = 0, RequestHeadersTimeout = TimeSpan.Zero },
            new RosBridgeServerOptions { Port = 0, KeepAliveTimeout = TimeSpan.FromDays(30) },
            new RosBridgeServerOptions { Port = 0, MaxPendingAuthentications = 0 },
            new RosBridgeServerOptions { Port = 0, MaxConnectionsPerAddress = 0 },
            new RosBridgeServerOptions { Port = 0, MaxHttpConnections = 0 },
        })
        {
            ArgumentException refused = await Assert.ThrowsAsync<ArgumentException>(() => RosBridgeServer.StartAsync(options));
            Assert.Matches("AuthenticationTimeout|IdleTimeout|RequestHeadersTimeout|KeepAliveTimeout|MaxPendingAuthentications|MaxConnectionsPerAddress", refused.Message);
        }
    }

    private static Authentication Auth() => RosAuthentication.Create(Secret, "client", "bridge", "user", TimeSpan.FromMinutes(1));

    // Reads (and ignores, e.g. a 408) until the server closes the connection, within a bounded wait.
    private static async Task EndedAsync(NetworkStream stream, string what)
    {
        byte[] buffer = new byte[1024];
        using var timeout = new CancellationTokenSource(Wait.Default);
        try
        {
            while (await stream.ReadAsync(buffer, timeout.Token) > 0)
            {
            }
        }
        catch (OperationCanceledException)
        {
            throw new TimeoutException($"Timed out after {Wait.Default.TotalSeconds:0} s waiting for {what}.");
        }
        catch (System.IO.IOException)
        {
            // Reset rather than closed: cut off all the same.
        }
    }

    // Whether a new client gets in within a bounded time: Kestrel counts a connection gone once it sees it closed.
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
            catch (Exception e) when (e is WebSocketException or InvalidOperationException)
            {
                await Task.Delay(50);
            }
        }

        return false;
    }
}

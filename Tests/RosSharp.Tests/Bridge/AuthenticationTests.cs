namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Net.WebSockets;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

public class AuthenticationTests
{
    private const string Secret = "a secret only the tests share";

    [Fact]
    public void The_mac_is_the_lowercase_hex_sha512_of_the_fields_concatenated_with_times_in_whole_seconds()
    {
        Authentication auth = RosAuthentication.Create(Secret, "10.0.0.2", "10.0.0.1", "admin", "r4nd", DateTimeOffset.FromUnixTimeMilliseconds(1_700_000_000_250), DateTimeOffset.FromUnixTimeSeconds(1_700_000_600));

        byte[] expected = System.Security.Cryptography.SHA512.HashData(System.Text.Encoding.UTF8.GetBytes(Secret + "10.0.0.2" + "10.0.0.1" + "r4nd" + "1700000000" + "admin" + "1700000600"));
        Assert.Equal(Convert.ToHexString(expected).ToLowerInvariant(), auth.mac);
        Assert.Equal(1_700_000_000, auth.t.secs);
        Assert.Equal(250_000_000, auth.t.nsecs);
        Assert.Equal(1_700_000_600, auth.end.secs);
    }

    [Fact]
    public void The_protocols_mac_is_the_one_the_client_sends_and_the_bridge_checks()
    {
        string mac = RosSharp.Protocol.RosAuthMac.Compute(Secret, "10.0.0.2", "10.0.0.1", "r4nd", 1_700_000_000, "admin", 1_700_000_600);

        byte[] expected = System.Security.Cryptography.SHA512.HashData(System.Text.Encoding.UTF8.GetBytes(Secret + "10.0.0.2" + "10.0.0.1" + "r4nd" + "1700000000" + "admin" + "1700000600"));
        Assert.Equal(Convert.ToHexString(expected).ToLowerInvariant(), mac);
        Assert.Equal(mac, RosAuthentication.ComputeMac(Secret, "10.0.0.2", "10.0.0.1", "r4nd", 1_700_000_000, "admin", 1_700_000_600));
    }

    [Fact]
    public async Task Clients_with_the_right_mac_are_let_in_and_their_messages_relayed()
    {
        await using RosBridgeServer bridge = await StartAsync();
        string topic = Names.Unique("/authenticated");
        await using RosSocket listener = await AuthenticatedAsync(bridge.Uri);
        var received = new Inbox<string>();
        listener.Subscribe<Std.String>(topic, m => received.Add(m.data));
        await listener.CaughtUpAsync();
        await using RosSocket talker = await AuthenticatedAsync(bridge.Uri);

        talker.Publish(talker.Advertise<Std.String>(topic), new Std.String { data = "let in" });

        Assert.Equal("let in", await received.NextAsync());
        Assert.All(bridge.GetConnectionStatistics(), c => Assert.True(c.IsAuthenticated));
    }

    [Fact]
    public async Task A_wrong_mac_is_refused_and_the_client_disconnected()
    {
        await using RosBridgeServer bridge = await StartAsync();
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);

        await client.SendAsync(RosAuthentication.Create("not the secret", "client", "bridge", "user", TimeSpan.FromMinutes(1)));
        (WebSocketCloseStatus? status, string? reason, List<JsonElement> before) = await client.ClosedAsync();

        Assert.Equal(WebSocketCloseStatus.PolicyViolation, status);
        Assert.Contains("wrong MAC", reason);
        Assert.Contains("wrong MAC", Assert.Single(before).Str("msg"));
        await Wait.UntilAsync(() => bridge.ConnectionCount == 0, "the refused client is gone");
    }

    [Fact]
    public async Task An_expired_end_is_refused_and_the_client_disconnected()
    {
        await using RosBridgeServer bridge = await StartAsync();
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        DateTimeOffset now = DateTimeOffset.UtcNow;

        await client.SendAsync(RosAuthentication.Create(Secret, "client", "bridge", "user", "r", now, now.AddSeconds(-2)));
        (WebSocketCloseStatus? status, string? reason, _) = await client.ClosedAsync();

        Assert.Equal(WebSocketCloseStatus.PolicyViolation, status);
        Assert.Contains("expired", reason);
    }

    [Fact]
    public async Task A_request_time_far_from_the_bridges_clock_is_refused()
    {
        await using RosBridgeServer bridge = await StartAsync();
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        DateTimeOffset past = DateTimeOffset.UtcNow.AddMinutes(-10);

        await client.SendAsync(RosAuthentication.Create(Secret, "client", "bridge", "user", "r", past, past.AddHours(1)));
        (WebSocketCloseStatus? status, string? reason, _) = await client.ClosedAsync();

        Assert.Equal(WebSocketCloseStatus.PolicyViolation, status);
        Assert.Contains("clock", reason);
    }

    [Fact]
    public async Task A_client_that_publishes_before_authenticating_is_disconnected_and_nothing_it_sent_is_relayed()
    {
        await using RosBridgeServer bridge = await StartAsync();
        string topic = Names.Unique("/intruded");
        await using RosSocket listener = await AuthenticatedAsync(bridge.Uri);
        var received = new Inbox<string>();
        listener.Subscribe<Std.String>(topic, m => received.Add(m.data));
        await listener.CaughtUpAsync();
        await using RawClient intruder = await RawClient.ConnectAsync(bridge.Uri);

        await intruder.SendAsync(new { op = "advertise", topic, type = "std_msgs/String" });
        await intruder.SendAsync(new { op = "publish", topic, msg = new { data = "from the intruder" } });
        await intruder.SendAsync(RosAuthentication.Create(Secret, "client", "bridge", "user", TimeSpan.FromMinutes(1)));
        await intruder.SendAsync(new { op = "publish", topic, msg = new { data = "after a late auth" } });
        (WebSocketCloseStatus? status, string? reason, _) = await intruder.ClosedAsync();
        await using RosSocket honest = await AuthenticatedAsync(bridge.Uri);
        honest.Publish(honest.Advertise<Std.String>(topic), new Std.String { data = "from an authenticated client" });

        Assert.Equal(WebSocketCloseStatus.PolicyViolation, status);
        Assert.Contains("first message must be 'auth'", reason);
        Assert.Equal("from an authenticated client", await received.NextAsync());
        Assert.False(received.TryTake(out _));
    }

    [Fact]
    public async Task The_same_auth_replayed_on_a_second_connection_is_refused_and_a_fresh_rand_is_let_in()
    {
        await using RosBridgeServer bridge = await StartAsync();
        Authentication auth = RosAuthentication.Create(Secret, "client", "bridge", "user", TimeSpan.FromMinutes(1));
        await using RawClient first = await RawClient.ConnectAsync(bridge.Uri);
        await first.SendAsync(auth);
        Assert.Empty(await first.CaughtUpAsync());

        await using RawClient replay = await RawClient.ConnectAsync(bridge.Uri);
        await replay.SendAsync(auth);
        (WebSocketCloseStatus? status, string? reason, List<JsonElement> before) = await replay.ClosedAsync();
        await using RawClient fresh = await RawClient.ConnectAsync(bridge.Uri);
        await fresh.SendAsync(RosAuthentication.Create(Secret, "client", "bridge", "user", TimeSpan.FromMinutes(1)));

        Assert.Equal(WebSocketCloseStatus.PolicyViolation, status);
        Assert.Contains("already used", reason);
        Assert.Contains("already used", Assert.Single(before).Str("msg"));
        Assert.Empty(await fresh.CaughtUpAsync());
        // The first connection stays in: refusing the copy does not undo the original.
        Assert.Empty(await first.CaughtUpAsync());
    }

    [Fact]
    public async Task A_client_that_sends_malformed_json_first_is_disconnected()
    {
        await using RosBridgeServer bridge = await StartAsync();
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);

        await client.SendTextAsync("{not json");
        (WebSocketCloseStatus? status, _, _) = await client.ClosedAsync();

        Assert.Equal(WebSocketCloseStatus.PolicyViolation, status);
    }

    [Fact]
    public async Task A_bridge_without_a_secret_accepts_an_auth_unchecked_and_clients_that_never_send_one()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);

        await client.SendAsync(RosAuthentication.Create("whatever", "client", "bridge", "user", TimeSpan.FromMinutes(1)));

        Assert.Empty(await client.CaughtUpAsync());
    }

    private static Task<RosBridgeServer> StartAsync() =>
        RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, AuthenticationSecret = Secret });

    private static async Task<RosSocket> AuthenticatedAsync(Uri uri)
    {
        RosSocket socket = await BridgeClient.ConnectAsync(uri);
        await Wait.ForAsync(socket.AuthenticateAsync(RosAuthentication.Create(Secret, "127.0.0.1", uri.Host, "user", TimeSpan.FromMinutes(1))), "the auth to be sent");
        return socket;
    }
}

namespace RosSharp.Tests.Reliability;

using System;
using System.Linq;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// What a reconnecting socket writes first on a new connection, and how it tells a refused
/// authentication from a lost connection, against a scripted bridge that answers pings.
/// </summary>
[TestKind(Kind.Integration)]
public class AuthenticationAfterReconnectTests : LoopbackSocketTest
{
    private static readonly ReconnectOptions Fast = ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(20), MaxDelay = TimeSpan.FromMilliseconds(200) };

    public AuthenticationAfterReconnectTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Fact]
    public async Task An_auth_sent_by_hand_goes_again_first_on_the_new_connection_before_the_replayed_announcements()
    {
        await using LoopbackBridge bridge = await StartAsync();
        await using RosSocket socket = await ConnectAsync(bridge, "net");
        Authentication auth = RosAuthentication.Create("secret", "client", "bridge", "user", TimeSpan.FromMinutes(1));
        await socket.AuthenticateAsync(auth).WaitAsync(Bound);
        socket.Subscribe<Std.String>(UniqueName.For("/heard"), _ => { });
        socket.Advertise<Std.String>(UniqueName.For("/spoken"));
        await bridge.WaitForOpAsync("advertise");

        bridge.AbortConnections();
        await Poll.UntilAsync(() => bridge.CountOf("advertise") == 2, "the announcements to be replayed");
        await socket.PingAsync().WaitAsync(Bound);

        JsonElement[] second = bridge.ReceivedMessages().Skip(3).ToArray();
        Assert.Equal(new[] { "auth", "subscribe", "advertise", "call_service" }, second.Select(m => m.GetProperty("op").GetString()).Take(4).ToArray());
        Assert.Equal(auth.rand, second[0].GetProperty("rand").GetString());
        Assert.Equal(auth.mac, second[0].GetProperty("mac").GetString());
        Assert.Equal(RosSocketState.Connected, socket.State);
    }

    [Fact]
    public async Task An_auth_sent_by_hand_while_reconnecting_goes_first_on_the_new_connection_and_only_once()
    {
        LoopbackBridge bridge = await StartAsync();
        int port = bridge.Uri.Port;
        await using RosSocket socket = await ConnectAsync(bridge, "net");
        await socket.AuthenticateAsync(ByHand("r1")).WaitAsync(Bound);
        socket.Subscribe<Std.String>(UniqueName.For("/heard"), _ => { });
        await socket.PingAsync().WaitAsync(Bound);

        await bridge.DisposeAsync();
        await Poll.UntilAsync(() => socket.State == RosSocketState.Reconnecting, "the socket to start reconnecting");
        Task sent = socket.AuthenticateAsync(ByHand("r2"));
        await using LoopbackBridge restarted = await StartAsync(port: port);
        await sent.WaitAsync(Bound);
        await Poll.UntilAsync(() => socket.State == RosSocketState.Connected, "the socket to reconnect");
        await socket.PingAsync().WaitAsync(Bound);

        Assert.Equal(new[] { "r2" }, restarted.ReceivedOps("auth").Select(m => m.GetProperty("rand").GetString()).ToArray());
        Assert.Equal(new[] { "auth", "subscribe" }, restarted.ReceivedMessages().Select(m => m.GetProperty("op").GetString()).Take(2).ToArray());
    }

    [Fact]
    public async Task With_Authenticate_set_every_connection_starts_with_a_fresh_auth_and_the_first_ping_after_it_is_answered()
    {
        await using LoopbackBridge bridge = await StartAsync();
        int made = 0;
        await using RosSocket socket = await ConnectAsync(bridge, "net", () => RosAuthentication.Create("secret", "client", "bridge", "user", "r" + Interlocked.Increment(ref made), DateTimeOffset.UtcNow, DateTimeOffset.UtcNow.AddMinutes(1)));
        socket.Subscribe<Std.String>(UniqueName.For("/heard"), _ => { });
        await socket.PingAsync().WaitAsync(Bound);

        bridge.AbortConnections();
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 2, "the subscription to be replayed");
        await socket.PingAsync().WaitAsync(Bound);

        Assert.Equal(2, Volatile.Read(ref made));
        string[] ops = bridge.ReceivedMessages().Select(m => m.GetProperty("op").GetString()!).ToArray();
        int secondStart = Array.IndexOf(ops, "auth", 1);
        Assert.Equal("auth", ops[0]);
        Assert.Equal(new[] { "auth", "subscribe", "call_service" }, ops.Skip(secondStart).Take(3).ToArray());
        Assert.Equal(new[] { "r1", "r2" }, bridge.ReceivedOps("auth").Select(m => m.GetProperty("rand").GetString()).ToArray());
    }

    [Fact]
    public async Task A_close_right_after_the_auth_on_a_transport_that_cannot_say_how_is_a_refusal_and_closes_the_socket()
    {
        await using LoopbackBridge bridge = await StartAsync(closeAuthOnConnection: 2);
        // By hand: the first connection's auth then awaits no answer, so only the second one's can be refused.
        await using RosSocket socket = await ConnectAsync(bridge, "user");
        await socket.AuthenticateAsync(RosAuthentication.Create("secret", "client", "bridge", "user", TimeSpan.FromMinutes(1))).WaitAsync(Bound);
        await socket.PingAsync().WaitAsync(Bound);

        bridge.AbortConnections();

        await socket.Completion.WaitAsync(Bound);
        Assert.Equal("the bridge refused the authentication: it closed the connection before answering what followed the auth", ((RosConnectionException)socket.CloseReason!).Cause);
        Assert.Equal(2, bridge.Connections.Count);
        var error = await Assert.ThrowsAsync<RosConnectionException>(() => socket.PingAsync().WaitAsync(Bound));
        Assert.Contains("refused the authentication", error.Message, StringComparison.Ordinal);
    }

    [Fact]
    public async Task A_normal_close_right_after_the_auth_is_a_lost_connection_and_the_socket_reconnects()
    {
        await using LoopbackBridge bridge = await StartAsync(closeAuthOnConnection: 2);
        await using RosSocket socket = await ConnectAsync(bridge, "net", () => RosAuthentication.Create("secret", "client", "bridge", "user", TimeSpan.FromMinutes(1)));
        await socket.PingAsync().WaitAsync(Bound);

        bridge.AbortConnections();

        await Poll.UntilAsync(() => bridge.Connections.Count == 3, "a third connection after the second was closed with 1000");
        await socket.PingAsync().WaitAsync(Bound);
        Assert.Equal(RosSocketState.Connected, socket.State);
        Assert.Equal(3, bridge.CountOf("auth"));
    }

    /// <summary>A scripted bridge (on <paramref name="port"/>, or one the OS picks) that refuses every call at once, as rosbridge refuses a ping; and closes connection <paramref name="closeAuthOnConnection"/> politely (1000) when its auth arrives.</summary>
    private static async Task<LoopbackBridge> StartAsync(int closeAuthOnConnection = 0, int port = 0)
    {
        LoopbackBridge bridge = await LoopbackBridge.StartAsync(port);
        bridge.OnText = async (connection, text) =>
        {
            using JsonDocument message = JsonDocument.Parse(text);
            string? op = message.RootElement.GetProperty("op").GetString();
            if (op == "auth" && closeAuthOnConnection > 0 && ReferenceEquals(bridge.Connections.ElementAtOrDefault(closeAuthOnConnection - 1), connection))
            {
                await connection.CloseAsync();
            }
            else if (op == "call_service")
            {
                string? id = message.RootElement.GetProperty("id").GetString();
                string? service = message.RootElement.GetProperty("service").GetString();
                await connection.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id, service, values = "no such service", result = false }));
            }
        };
        return bridge;
    }

    private static Authentication ByHand(string rand) =>
        RosAuthentication.Create("secret", "client", "bridge", "user", rand, DateTimeOffset.UtcNow, DateTimeOffset.UtcNow.AddMinutes(1));

    private async Task<RosSocket> ConnectAsync(LoopbackBridge bridge, string transport, Func<Authentication>? authenticate = null) =>
        await TestTransports.ConnectAsync(transport, "microsoft", bridge.Uri, Output, o => o with { Reconnect = Fast, Authenticate = authenticate });
}

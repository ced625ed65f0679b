namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// A reconnecting socket against this project's bridge with a secret: rosbridge authenticates each
/// connection on its own, so the socket authenticates every new connection first, before it
/// replays its subscriptions, advertisements and services.
/// </summary>
[TestKind(Kind.Integration)]
public sealed class ReauthenticationTests : IAsyncDisposable
{
    private const string Secret = "a secret only the tests share";
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(20);
    private readonly ITestOutputHelper output;
    private readonly List<IAsyncDisposable> owned = new();

    public ReauthenticationTests(ITestOutputHelper output)
    {
        this.output = output;
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task After_the_bridge_restarts_the_socket_authenticates_again_and_its_subscription_advertisement_and_service_work(string transport)
    {
        RosBridgeServer bridge = await StartBridgeAsync(0, Secret);
        int port = bridge.Uri.Port;
        int made = 0;
        RosSocket socket = await ConnectAsync(transport, bridge.Uri, () =>
        {
            Interlocked.Increment(ref made);
            return Authentication(Secret);
        });
        string heard = UniqueName.For("/heard");
        string spoken = UniqueName.For("/spoken");
        string service = UniqueName.For("/echo");
        var received = new TaskCompletionSource<string>(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.Subscribe<Std.String>(heard, m => received.TrySetResult(m.data));
        string publication = socket.Advertise<Std.String>(spoken);
        socket.AdvertiseService<Std.String, Std.String>(service, (Std.String request, out Std.String response) =>
        {
            response = new Std.String { data = "echo " + request.data };
            return true;
        });
        await socket.PingAsync().WaitAsync(Limit);

        await bridge.DisposeAsync();
        await Poll.UntilAsync(() => socket.State == RosSocketState.Reconnecting, "the socket to start reconnecting", Limit);
        bridge = await StartBridgeAsync(port, Secret);
        await Poll.UntilAsync(() => socket.State == RosSocketState.Connected, "the socket to reconnect", Limit);
        // The ping goes out after the auth and the replay: once answered, the bridge has both.
        await socket.PingAsync().WaitAsync(Limit);

        Assert.Equal(2, Volatile.Read(ref made));
        Assert.True(Assert.Single(bridge.GetConnectionStatistics()).IsAuthenticated);
        RosSocket other = await ConnectAsync(transport, bridge.Uri, () => Authentication(Secret), reconnect: false);
        var echoed = new TaskCompletionSource<string>(TaskCreationOptions.RunContinuationsAsynchronously);
        other.Subscribe<Std.String>(spoken, m => echoed.TrySetResult(m.data));
        await other.PingAsync().WaitAsync(Limit);

        other.Publish(other.Advertise<Std.String>(heard), new Std.String { data = "after the restart" });
        Assert.Equal("after the restart", await received.Task.WaitAsync(Limit));
        socket.Publish(publication, new Std.String { data = "advertised again" });
        Assert.Equal("advertised again", await echoed.Task.WaitAsync(Limit));
        Std.String answer = await other.CallServiceAsync<Std.String, Std.String>(service, new Std.String { data = "hi" }).WaitAsync(Limit);
        Assert.Equal("echo hi", answer.data);
        Assert.Equal(RosSocketState.Connected, socket.State);
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task A_refused_reauthentication_closes_the_socket_with_the_bridges_reason_and_fails_what_waits(string transport)
    {
        RosBridgeServer bridge = await StartBridgeAsync(0, Secret);
        int port = bridge.Uri.Port;
        RosSocket socket = await ConnectAsync(transport, bridge.Uri, () => Authentication(Secret));
        socket.Subscribe<Std.String>(UniqueName.For("/heard"), _ => { });
        await socket.PingAsync().WaitAsync(Limit);

        await bridge.DisposeAsync();
        await Poll.UntilAsync(() => socket.State == RosSocketState.Reconnecting, "the socket to start reconnecting", Limit);
        bridge = await StartBridgeAsync(port, "another secret");

        await socket.Completion.WaitAsync(Limit);
        Assert.Equal(RosSocketState.Closed, socket.State);
        Assert.Contains("refused the authentication: auth: wrong MAC", socket.CloseReason?.Message, StringComparison.Ordinal);
        var error = await Assert.ThrowsAsync<RosConnectionException>(() => socket.PingAsync());
        Assert.Contains("wrong MAC", error.Message, StringComparison.Ordinal);
        await Poll.UntilAsync(() => bridge.ConnectionCount == 0, "the refused connection to be gone", Limit);
    }

    [Fact]
    public async Task A_first_connection_refused_for_a_wrong_secret_closes_the_socket_saying_so_rather_than_reconnecting()
    {
        RosBridgeServer bridge = await StartBridgeAsync(0, Secret);

        RosSocket socket = await ConnectAsync("net", bridge.Uri, () => Authentication("not the secret"));

        await socket.Completion.WaitAsync(Limit);
        Assert.Contains("refused the authentication: auth: wrong MAC", socket.CloseReason?.Message, StringComparison.Ordinal);
    }

    public async ValueTask DisposeAsync()
    {
        for (int i = owned.Count - 1; i >= 0; i--)
        {
            await owned[i].DisposeAsync();
        }
    }

    private static Authentication Authentication(string secret) =>
        RosAuthentication.Create(secret, "client", "bridge", "user", TimeSpan.FromMinutes(1));

    private async Task<RosBridgeServer> StartBridgeAsync(int port, string secret)
    {
        RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = port, AuthenticationSecret = secret });
        owned.Add(bridge);
        return bridge;
    }

    private async Task<RosSocket> ConnectAsync(string transport, Uri uri, Func<Authentication> authenticate, bool reconnect = true)
    {
        RosSocket socket = await TestTransports.ConnectAsync(transport, "microsoft", uri, output, o => o with
        {
            Authenticate = authenticate,
            Reconnect = reconnect ? ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(20), MaxDelay = TimeSpan.FromMilliseconds(200) } : ReconnectOptions.Default,
        });
        owned.Add(socket);
        return socket;
    }
}

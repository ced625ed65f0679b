namespace RosSharp.Tests.RealRos1;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using StdString = RosSharp.RosBridgeClient.MessageTypes.Std.String;

// Authentication against the real ROS 1 rosbridge_server with _authenticate:=true and rosauth's
// MAC check beside it. That bridge sends nothing for an accepted auth; it closes the connection,
// with no status and no reason, at a refused one and at a first message that is not an auth.
[TestKind(Kind.RealRos)]
public class RealRos1AuthenticationTests
{
    private static readonly TimeSpan Delivery = TimeSpan.FromSeconds(20);
    private readonly ITestOutputHelper output;

    public RealRos1AuthenticationTests(ITestOutputHelper output) => this.output = output;

    [RealRos1AuthFact]
    public async Task An_authenticated_socket_gets_through_and_its_messages_reach_another()
    {
        string topic = UniqueName.For("/rossharp_auth");
        await using RosSocket subscriber = await RealRos1.ConnectAsync(output);
        await using RosSocket publisher = await RealRos1.ConnectAsync(output);
        var received = new ConcurrentQueue<string>();
        subscriber.Subscribe<StdString>(topic, message => received.Enqueue(message.data));
        string id = publisher.Advertise<StdString>(topic);

        await RealRos1.PublishUntilReceivedAsync(publisher, id, received, "authenticated", Delivery);

        Assert.Equal(RosSocketState.Connected, subscriber.State);
        Assert.Equal(RosSocketState.Connected, publisher.State);
    }

    [RealRos1AuthFact]
    public async Task A_wrong_secret_fails_the_connect_naming_the_authentication_and_is_not_retried()
    {
        RosSocketOptions options = TestTransports.Options("microsoft", output) with
        {
            AutoConnect = false,
            Authenticate = () => RealRos1.Authentication("not the bridge's secret"),
            Reconnect = ReconnectOptions.On,
        };
        await using var socket = new RosSocket(new WebSocketNetProtocol(RealRos1.Uri!), options);
        var states = new ConcurrentQueue<RosSocketState>();
        socket.StateChanged += (_, state) => states.Enqueue(state);

        // The connect returns once the WebSocket is open (the auth's answer is the bridge's silence);
        // the refusal then ends the socket, and every call after it fails with that reason.
        await socket.ConnectAsync().WaitAsync(Poll.DefaultTimeout);
        await socket.Completion.WaitAsync(Poll.DefaultTimeout);
        RosConnectionException refused = await Assert.ThrowsAsync<RosConnectionException>(() => socket.PingAsync().WaitAsync(Poll.DefaultTimeout));

        output.WriteLine(refused.Message);
        Assert.Contains("refused the authentication", refused.Message, StringComparison.Ordinal);
        Assert.Contains("refused the authentication", socket.CloseReason?.Message, StringComparison.Ordinal);
        Assert.Equal(RosSocketState.Closed, socket.State);
        Assert.DoesNotContain(RosSocketState.Reconnecting, states);
    }

    [RealRos1AuthFact]
    public async Task A_socket_that_does_not_authenticate_is_shut_out_and_its_message_goes_nowhere()
    {
        string topic = UniqueName.For("/rossharp_unauthenticated");
        await using RosSocket listener = await RealRos1.ConnectAsync(output);
        var received = new ConcurrentQueue<string>();
        listener.Subscribe<StdString>(topic, message => received.Enqueue(message.data));
        await using var intruder = new RosSocket(new WebSocketNetProtocol(RealRos1.Uri!), TestTransports.Options("microsoft", output) with { AutoConnect = false });
        await intruder.ConnectAsync().WaitAsync(Poll.DefaultTimeout);

        intruder.Publish(intruder.Advertise<StdString>(topic), new StdString { data = "unauthenticated" });

        await intruder.Completion.WaitAsync(Poll.DefaultTimeout);
        Assert.Equal(RosSocketState.Closed, intruder.State);

        // The intruder's publish went out before it was shut out; an authenticated one sent after
        // that arrives, and the intruder's, had the bridge taken it, would have come first.
        await using RosSocket honest = await RealRos1.ConnectAsync(output);
        await RealRos1.PublishUntilReceivedAsync(honest, honest.Advertise<StdString>(topic), received, "authenticated", Delivery);
        Assert.DoesNotContain("unauthenticated", received);
    }

    [RealRos1AuthFact(needsRig: true)]
    public async Task After_the_bridge_process_is_killed_and_started_again_a_reconnecting_socket_authenticates_again_and_its_subscription_and_advertisement_work()
    {
        string inbound = UniqueName.For("/rossharp_reauth_in");
        string outbound = UniqueName.For("/rossharp_reauth_out");
        var states = new ConcurrentQueue<RosSocketState>();
        await using RosSocket survivor = await RealRos1.ConnectAsync(output, options => options with { Reconnect = ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(200), MaxDelay = TimeSpan.FromSeconds(1) } });
        survivor.StateChanged += (_, state) => states.Enqueue(state);
        var heard = new ConcurrentQueue<string>();
        survivor.Subscribe<StdString>(inbound, message => heard.Enqueue(message.data));
        string advertised = survivor.Advertise<StdString>(outbound);

        (int exit, string stdout, string stderr) = await ChildProcess.RunToEndAsync("bash", new[] { RealRos1.RigScript!, "restart-bridge" }, TimeSpan.FromSeconds(30));
        output.WriteLine(stdout + stderr);
        Assert.Equal(0, exit);
        await Poll.UntilAsync(() => states.Contains(RosSocketState.Reconnecting) && survivor.State == RosSocketState.Connected, "the socket to reconnect to the restarted bridge", TimeSpan.FromSeconds(30));

        // A fresh socket on the new bridge: what it publishes reaches the restored subscription,
        // and what the survivor publishes on its restored advertisement reaches it.
        await using RosSocket other = await RealRos1.ConnectAsync(output);
        var echoed = new ConcurrentQueue<string>();
        other.Subscribe<StdString>(outbound, message => echoed.Enqueue(message.data));
        await RealRos1.PublishUntilReceivedAsync(other, other.Advertise<StdString>(inbound), heard, "to the survivor", Delivery);
        await RealRos1.PublishUntilReceivedAsync(survivor, advertised, echoed, "from the survivor", Delivery);

        // Had anything gone out before the new auth, the bridge would have closed the connection.
        Assert.Equal(RosSocketState.Connected, survivor.State);
        Assert.Single(states, state => state == RosSocketState.Reconnecting);
    }
}

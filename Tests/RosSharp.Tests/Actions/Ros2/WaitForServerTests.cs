namespace RosSharp.Tests.Actions.Ros2;

extern alias ros2;

using System;
using System.Diagnostics;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Rosapi;
using RosSharp.Tests.Bridge;
using RosSharp.Tests.EndToEnd;
using Xunit;
using FibonacciActionClient = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionClient;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros2.FibonacciActionServer;

// The ROS 2 client asks rosapi (/rosapi/action_servers) whether an action has a server, because
// the real ROS 2 bridge never answers a goal to an action nobody serves. Against the embedded
// bridge, which answers that service from the actions its clients advertise, or does not.
[TestKind(Kind.Integration)]
public class WaitForServerTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task Waiting_is_true_when_a_server_has_advertised_the_action()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        await StartServerAsync(await session.ConnectAsync(), name);
        var client = Client(await session.ConnectAsync(), name);

        Assert.True(await client.WaitForServerAsync(Limit).WaitAsync(Limit));
    }

    [Fact]
    public async Task Waiting_asks_again_until_a_server_advertises_the_action()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        var client = Client(await session.ConnectAsync(), name);
        Task<bool> waiting = client.WaitForServerAsync(Limit);
        await StartServerAsync(await session.ConnectAsync(), name);

        Assert.True(await waiting.WaitAsync(Limit));
    }

    [Fact]
    public async Task Waiting_is_false_at_its_timeout_when_nobody_serves_the_action()
    {
        await using var session = await BridgeSession.StartAsync();
        // Another action is served: only the name asked about counts.
        await StartServerAsync(await session.ConnectAsync(), BridgeSession.UniqueName("other"));
        var client = Client(await session.ConnectAsync(), BridgeSession.UniqueName("nobody"));
        var clock = Stopwatch.StartNew();

        Assert.False(await client.WaitForServerAsync(TimeSpan.FromMilliseconds(500)).WaitAsync(Limit));
        Assert.InRange(clock.Elapsed, TimeSpan.FromMilliseconds(490), TimeSpan.FromSeconds(3));
    }

    [Fact]
    public async Task Waiting_is_false_once_the_server_has_withdrawn_the_action()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        RosSocket serverSocket = await session.ConnectAsync();
        FibonacciActionServer server = await StartServerAsync(serverSocket, name);
        var client = Client(await session.ConnectAsync(), name);
        Assert.True(await client.WaitForServerAsync(Limit).WaitAsync(Limit));

        server.Terminate();
        // The withdrawal travels on the server's connection: the client's call must not overtake it.
        await serverSocket.PingAsync();

        // The embedded bridge drops a withdrawn action from the list at once. The real rosapi would
        // keep listing it (rosbridge never destroys the ActionServer it made), and so answer true.
        Assert.False(await client.WaitForServerAsync(TimeSpan.FromMilliseconds(300)).WaitAsync(Limit));
    }

    [Fact]
    public async Task Without_rosapi_waiting_says_it_cannot_know_at_once_instead_of_answering()
    {
        await using var session = await BridgeSession.StartAsync(rosapi: false);
        string name = BridgeSession.UniqueName("fibonacci");
        await StartServerAsync(await session.ConnectAsync(), name);
        var client = Client(await session.ConnectAsync(), name);
        var clock = Stopwatch.StartNew();

        // Even with a server up: without rosapi the client must not claim to know either way.
        var unknown = await Assert.ThrowsAsync<RosapiUnavailableException>(() => client.WaitForServerAsync(Limit).WaitAsync(Limit));

        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(5), $"refused after {clock.Elapsed.TotalMilliseconds} ms, not at once");
        Assert.Equal(name, unknown.ActionName);
        Assert.StartsWith($"cannot know whether action {name} has a server: rosapi is not answering", unknown.Message, StringComparison.Ordinal);
        Assert.Contains("/rosapi/action_servers failed", unknown.Reason, StringComparison.Ordinal);
        Assert.IsType<RosServiceException>(unknown.InnerException);
    }

    [Fact]
    public async Task A_rosapi_that_never_answers_is_cannot_know_within_the_timeout()
    {
        await using var session = await BridgeSession.StartAsync(rosapi: false);
        // A rosapi that takes every call and answers none (as a services glob that filters the
        // call out does on the real bridge, which then sends nothing).
        await using RawClient silent = await RawClient.ConnectAsync(session.Bridge.Uri);
        await silent.SendAsync(new { op = "advertise_service", service = "/rosapi/action_servers", type = GetActionServersRequest.RosMessageName });
        await silent.CaughtUpAsync();
        var client = Client(await session.ConnectAsync(), BridgeSession.UniqueName("fibonacci"));
        var clock = Stopwatch.StartNew();

        var unknown = await Assert.ThrowsAsync<RosapiUnavailableException>(() => client.WaitForServerAsync(TimeSpan.FromMilliseconds(400)).WaitAsync(Limit));

        Assert.InRange(clock.Elapsed, TimeSpan.FromMilliseconds(390), TimeSpan.FromSeconds(3));
        Assert.Contains("did not answer within 0.4 s", unknown.Reason, StringComparison.Ordinal);
    }

    [Fact]
    public async Task Waiting_without_end_stops_when_its_token_fires()
    {
        await using var session = await BridgeSession.StartAsync();
        var client = Client(await session.ConnectAsync(), BridgeSession.UniqueName("nobody"));
        using var stop = new CancellationTokenSource(TimeSpan.FromMilliseconds(300));
        var clock = Stopwatch.StartNew();

        await Assert.ThrowsAnyAsync<OperationCanceledException>(() => client.WaitForServerAsync(Timeout.InfiniteTimeSpan, stop.Token).WaitAsync(Limit));

        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(5), $"stopped after {clock.Elapsed.TotalMilliseconds} ms");
    }

    [Fact]
    public async Task The_reference_face_waits_for_the_server_as_the_async_client_does()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("fibonacci");
        var client = new FibonacciActionClient(name, await session.ConnectAsync(), _ => { });
        Assert.False(await client.WaitForServerAsync(TimeSpan.FromMilliseconds(200)).WaitAsync(Limit));

        await StartServerAsync(await session.ConnectAsync(), name);

        Assert.True(await client.WaitForServerAsync(Limit).WaitAsync(Limit));
    }

    private static ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> Client(RosSocket socket, string name) => new(socket, name);

    private static Task<FibonacciActionServer> StartServerAsync(RosSocket socket, string name) => Ros2ActionTests.StartServerAsync(socket, name, TimeSpan.Zero);
}

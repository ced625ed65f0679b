namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actionlib;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// ROS 1 goals across a drop of the connection, through the embedded bridge stopped and started
/// again on its port: a server's running goals end there, and a client's goal that had not gone
/// out by the drop ends LOST and never reaches a server after the reconnect.
/// </summary>
[TestKind(Kind.Integration)]
public sealed class Ros1ConnectionDropTests : IAsyncDisposable
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(15);
    private readonly ITestOutputHelper output;
    private readonly List<RosSocket> sockets = new();
    private RosBridgeServer? bridge;

    public Ros1ConnectionDropTests(ITestOutputHelper output)
    {
        this.output = output;
    }

    [Fact]
    public async Task A_servers_running_goal_ends_aborted_with_its_token_fired_and_is_listed_aborted_after_the_reconnect()
    {
        int port = await StartBridgeAsync();
        RosSocket serverSocket = await ConnectAsync(new WebSocketNetProtocol(bridge!.Uri));
        RosSocket clientSocket = await ConnectAsync(new WebSocketNetProtocol(bridge.Uri));
        string name = UniqueName.For("/fibonacci");
        var running = new TaskCompletionSource<GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult>>(TaskCreationOptions.RunContinuationsAsynchronously);
        await using var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(serverSocket, name, async goal =>
        {
            running.TrySetResult(goal);
            await Task.Delay(Timeout.Infinite, goal.CancellationToken);
            return new FibonacciResult();
        });
        server.Start();
        await using var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(clientSocket, name);
        Assert.True(await client.WaitForServerAsync(Limit), "the action server never published its status");
        GoalHandle<FibonacciFeedback, FibonacciResult> sent = client.SendGoal(new FibonacciGoal { order = 3 });
        GoalContext<FibonacciGoal, FibonacciFeedback, FibonacciResult> goal = await running.Task.WaitAsync(Limit);

        await bridge.DisposeAsync();

        Assert.Equal(ActionStatus.ABORTED, await goal.Completion.WaitAsync(Limit));
        Assert.True(goal.CancellationToken.IsCancellationRequested || await Fired(goal.CancellationToken), "the handler's token never fired");
        Assert.Contains("connection to rosbridge was lost", goal.StatusText, StringComparison.Ordinal);
        Assert.Equal(0, server.ActiveGoals);

        // What an actionlib client sees once both are back: the goal listed as aborted, with the reason.
        await RestartBridgeAsync(port, serverSocket, clientSocket);
        var listed = new TaskCompletionSource<GoalStatus>(TaskCreationOptions.RunContinuationsAsynchronously);
        clientSocket.Subscribe<GoalStatusArray>(name + "/status", GoalStatusArray.RosMessageName, array =>
        {
            if (array.status_list.FirstOrDefault(s => s.goal_id.id == sent.GoalId) is { } status)
            {
                listed.TrySetResult(status);
            }
        });
        GoalStatus after = await listed.Task.WaitAsync(Limit);
        Assert.Equal(GoalStatus.ABORTED, after.status);
        Assert.Contains("connection to rosbridge was lost", after.text, StringComparison.Ordinal);
    }

    [Fact]
    public async Task A_clients_goal_sent_while_reconnecting_ends_lost_and_is_never_sent()
    {
        int port = await StartBridgeAsync();
        // One socket for both: its subscriptions are restored before anything it queued, so a goal
        // that went out after the reconnect would reach the server for certain.
        RosSocket socket = await ConnectAsync(new WebSocketNetProtocol(bridge!.Uri));
        (ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult> server, ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client, List<int> executed) = await StartPairAsync(socket);
        await using (server)
        await using (client)
        {
            await bridge.DisposeAsync();
            await Poll.UntilAsync(() => socket.State == RosSocketState.Reconnecting, "the socket to start reconnecting", Limit);
            GoalHandle<FibonacciFeedback, FibonacciResult> unsent = client.SendGoal(new FibonacciGoal { order = 7 });
            GoalResult<FibonacciResult> lost = await unsent.GetResultAsync(Limit);

            Assert.Equal(ActionStatus.LOST, lost.Status);
            Assert.Contains("connection to rosbridge was lost", lost.StatusText, StringComparison.Ordinal);
            await RestartBridgeAsync(port, socket);
            await AssertOnlyTheNextGoalRunsAsync(client, executed);
        }
    }

    [Fact]
    public async Task A_clients_goal_still_queued_at_the_drop_ends_lost_and_is_never_sent_after_the_reconnect()
    {
        int port = await StartBridgeAsync();
        var held = new HoldingProtocol(new WebSocketNetProtocol(bridge!.Uri), "/hold");
        RosSocket socket = await ConnectAsync(held);
        (ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult> server, ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client, List<int> executed) = await StartPairAsync(socket);
        await using (server)
        await using (client)
        {
            // The writer is stuck on a message ahead of the goal, so the goal waits in the queue
            // when the connection drops, as a goal sent just before a break does.
            string hold = socket.Advertise<Std.String>(UniqueName.For("/hold"));
            socket.Publish(hold, new Std.String { data = "ahead of the goal" });
            await held.Holding.WaitAsync(Limit);
            GoalHandle<FibonacciFeedback, FibonacciResult> caught = client.SendGoal(new FibonacciGoal { order = 7 });

            await bridge.DisposeAsync();
            GoalResult<FibonacciResult> lost = await caught.GetResultAsync(Limit);

            Assert.Equal(ActionStatus.LOST, lost.Status);
            Assert.Contains("connection", lost.StatusText, StringComparison.Ordinal);
            await RestartBridgeAsync(port, socket);
            await AssertOnlyTheNextGoalRunsAsync(client, executed);
        }
    }

    public async ValueTask DisposeAsync()
    {
        foreach (RosSocket socket in sockets)
        {
            await socket.DisposeAsync();
        }

        if (bridge is not null)
        {
            await bridge.DisposeAsync();
        }
    }

    private static async Task<bool> Fired(CancellationToken token)
    {
        await Poll.UntilAsync(() => token.IsCancellationRequested, "the handler's token to fire", Limit);
        return true;
    }

    /// <summary>A goal after the reconnect succeeds, and it is the only one the server ever ran: had the caught goal gone out, it would have run first.</summary>
    private static async Task AssertOnlyTheNextGoalRunsAsync(ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult> client, List<int> executed)
    {
        Assert.True(await client.WaitForServerAsync(Limit), "the action server was not heard after the reconnect");
        GoalResult<FibonacciResult> next = await client.SendGoal(new FibonacciGoal { order = 5 }).GetResultAsync(Limit);
        Assert.Equal(ActionStatus.SUCCEEDED, next.Status);
        lock (executed)
        {
            Assert.Equal(new[] { 5 }, executed.ToArray());
        }
    }

    private static async Task<(ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>, ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>, List<int>)> StartPairAsync(RosSocket socket)
    {
        string name = UniqueName.For("/fibonacci");
        var executed = new List<int>();
        var server = new ActionServer<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, name, goal =>
        {
            lock (executed)
            {
                executed.Add(goal.Goal.order);
            }

            return Task.FromResult(new FibonacciResult { sequence = new[] { 0 } });
        });
        server.Start();
        // Long enough that the server heard before the drop still counts as heard while reconnecting.
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, name) { ServerTimeout = TimeSpan.FromSeconds(30) };
        Assert.True(await client.WaitForServerAsync(Limit), "the action server never published its status");
        return (server, client, executed);
    }

    private async Task<int> StartBridgeAsync()
    {
        bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 }, CancellationToken.None);
        return bridge.Uri.Port;
    }

    private async Task RestartBridgeAsync(int port, params RosSocket[] reconnecting)
    {
        bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = port }, CancellationToken.None);
        await Poll.UntilAsync(() => reconnecting.All(s => s.State == RosSocketState.Connected), "the sockets to reconnect", Limit);
        foreach (RosSocket socket in reconnecting)
        {
            // A round trip: the bridge has handled everything restored before it.
            await socket.PingAsync();
        }
    }

    private async Task<RosSocket> ConnectAsync(IProtocol protocol)
    {
        var options = RosSocketOptions.Default with
        {
            AutoConnect = false,
            Log = line => output.WriteLine(line),
            Reconnect = ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(20), MaxDelay = TimeSpan.FromMilliseconds(200) },
        };
        var socket = new RosSocket(protocol, options);
        sockets.Add(socket);
        await socket.ConnectAsync().WaitAsync(Limit);
        return socket;
    }

    /// <summary>
    /// A transport that holds the first message containing a marker until its connection ends,
    /// so what the socket queues behind it is still queued at the break; later connections pass
    /// everything.
    /// </summary>
    private sealed class HoldingProtocol : IProtocol
    {
        private readonly IProtocol inner;
        private readonly string marker;
        private readonly TaskCompletionSource<bool> holding = new(TaskCreationOptions.RunContinuationsAsynchronously);
        private int held;

        public HoldingProtocol(IProtocol inner, string marker)
        {
            this.inner = inner;
            this.marker = marker;
        }

        public Task Holding => holding.Task;

        public Uri Uri => inner.Uri;

        public bool IsAlive => inner.IsAlive;

        public Task ConnectAsync(CancellationToken cancellationToken) => inner.ConnectAsync(cancellationToken);

        public async Task SendAsync(ReadOnlyMemory<byte> utf8Text, CancellationToken cancellationToken)
        {
            if (Encoding.UTF8.GetString(utf8Text.Span).Contains(marker, StringComparison.Ordinal)
                && Encoding.UTF8.GetString(utf8Text.Span).Contains("\"publish\"", StringComparison.Ordinal)
                && Interlocked.Exchange(ref held, 1) == 0)
            {
                holding.TrySetResult(true);
                // Until the socket gives up on this connection (it broke).
                await Task.Delay(Timeout.Infinite, cancellationToken).ConfigureAwait(false);
            }

            await inner.SendAsync(utf8Text, cancellationToken).ConfigureAwait(false);
        }

        public Task<byte[]?> ReceiveAsync(CancellationToken cancellationToken) => inner.ReceiveAsync(cancellationToken);

        public Task CloseAsync(CancellationToken cancellationToken) => inner.CloseAsync(cancellationToken);

        public ValueTask DisposeAsync() => inner.DisposeAsync();
    }
}

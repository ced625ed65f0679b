namespace RosSharp.Tests.Reliability;

extern alias ros2;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Ros1 = RosSharp.RosBridgeClient.Actions.Ros1;
using Ros1Fib = RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using Ros1Status = RosSharp.RosBridgeClient.Actionlib.ActionStatus;
using Ros2 = ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using Ros2Fib = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using Ros2Status = ros2::RosSharp.RosBridgeClient.Actionlib.ActionStatus;

/// <summary>
/// The embedded bridge stopped and started again on the same port under a running client and
/// server, both with reconnect on: the goal in flight ends saying why, and the next one succeeds
/// with neither program restarted.
/// </summary>
[TestKind(Kind.Integration)]
public sealed class BridgeRestartTests : IAsyncDisposable
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(15);
    private readonly ITestOutputHelper output;
    private RosBridgeServer? bridge;
    private RosSocket? serverSocket;
    private RosSocket? clientSocket;

    public BridgeRestartTests(ITestOutputHelper output)
    {
        this.output = output;
    }

    [Fact]
    public async Task Under_a_running_ROS_2_client_and_server_the_goal_in_flight_ends_aborted_and_the_next_goal_after_the_restart_succeeds()
    {
        int port = await StartBridgeAndSocketsAsync();
        string name = UniqueName.For("/fibonacci");
        var server = new RosSharp.Samples.Fibonacci.Ros2.FibonacciActionServer(name, serverSocket!, _ => { }) { StepDelay = TimeSpan.FromMilliseconds(100) };
        server.Initialize();
        await serverSocket!.PingAsync();
        var client = new Ros2.ActionClient<Ros2Fib.FibonacciGoal, Ros2Fib.FibonacciFeedback, Ros2Fib.FibonacciResult>(clientSocket!, name);
        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        Ros2.GoalHandle<Ros2Fib.FibonacciFeedback, Ros2Fib.FibonacciResult> inFlight = await client.SendGoalAsync(new Ros2Fib.FibonacciGoal { order = 40 }, _ => firstFeedback.TrySetResult(true));
        await firstFeedback.Task.WaitAsync(Limit);

        await bridge!.DisposeAsync();
        Ros2.GoalResult<Ros2Fib.FibonacciResult> lost = await inFlight.GetResultAsync(Limit);

        Assert.Equal(Ros2Status.STATUS_ABORTED, lost.Status);
        Assert.Contains("connection was lost", lost.Error, StringComparison.Ordinal);
        await RestartBridgeAsync(port);
        Ros2.GoalHandle<Ros2Fib.FibonacciFeedback, Ros2Fib.FibonacciResult> next = await client.SendGoalAsync(new Ros2Fib.FibonacciGoal { order = 5 });
        Ros2.GoalResult<Ros2Fib.FibonacciResult> result = await next.GetResultAsync(Limit);
        Assert.Equal(Ros2Status.STATUS_SUCCEEDED, result.Status);
        Assert.Equal(new[] { 0, 1, 1, 2, 3, 5 }, result.Result!.sequence);
    }

    [Fact]
    public async Task Under_a_running_ROS_1_client_and_server_the_goal_in_flight_ends_lost_and_the_next_goal_after_the_restart_succeeds()
    {
        int port = await StartBridgeAndSocketsAsync();
        string name = UniqueName.For("/fibonacci");
        var server = new RosSharp.Samples.Fibonacci.Ros1.FibonacciActionServer(name, serverSocket!, _ => { }) { StepDelay = TimeSpan.FromMilliseconds(100) };
        server.Initialize();
        await using var client = new Ros1.ActionClient<Ros1Fib.FibonacciGoal, Ros1Fib.FibonacciFeedback, Ros1Fib.FibonacciResult>(clientSocket!, name);
        Assert.True(await client.WaitForServerAsync(Limit), "the action server never published its status");
        var firstFeedback = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        Ros1.GoalHandle<Ros1Fib.FibonacciFeedback, Ros1Fib.FibonacciResult> inFlight = client.SendGoal(new Ros1Fib.FibonacciGoal { order = 40 }, _ => firstFeedback.TrySetResult(true));
        await firstFeedback.Task.WaitAsync(Limit);

        await bridge!.DisposeAsync();
        Ros1.GoalResult<Ros1Fib.FibonacciResult> lost = await inFlight.GetResultAsync(Limit);

        Assert.Equal(Ros1Status.LOST, lost.Status);
        Assert.Contains("connection was lost", lost.StatusText, StringComparison.Ordinal);
        await RestartBridgeAsync(port);
        Ros1.GoalHandle<Ros1Fib.FibonacciFeedback, Ros1Fib.FibonacciResult> next = client.SendGoal(new Ros1Fib.FibonacciGoal { order = 5 });
        Ros1.GoalResult<Ros1Fib.FibonacciResult> result = await next.GetResultAsync(Limit);
        Assert.Equal(Ros1Status.SUCCEEDED, result.Status);
        Assert.Equal(new[] { 0, 1, 1, 2, 3, 5 }, result.Result!.sequence);
    }

    [Fact]
    public async Task A_pending_call_fails_with_RosConnectionException_when_the_bridge_stops()
    {
        await StartBridgeAndSocketsAsync();
        string service = UniqueName.For("/slow");
        var release = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        var called = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        serverSocket!.AdvertiseService<RosSharp.RosBridgeClient.MessageTypes.Std.String, RosSharp.RosBridgeClient.MessageTypes.Std.String>(service, async (request, _) =>
        {
            called.TrySetResult(true);
            await release.Task.ConfigureAwait(false);
            return request;
        });
        await serverSocket.PingAsync();
        Task call = clientSocket!.CallServiceAsync<RosSharp.RosBridgeClient.MessageTypes.Std.String, RosSharp.RosBridgeClient.MessageTypes.Std.String>(service, new RosSharp.RosBridgeClient.MessageTypes.Std.String { data = "hi" }, TimeSpan.FromSeconds(60));
        await called.Task.WaitAsync(Limit);

        await bridge!.DisposeAsync();

        await Assert.ThrowsAsync<RosConnectionException>(() => call.WaitAsync(Limit));
        release.TrySetResult(true);
    }

    public async ValueTask DisposeAsync()
    {
        foreach (RosSocket? socket in new[] { clientSocket, serverSocket })
        {
            if (socket is not null)
            {
                await socket.DisposeAsync();
            }
        }

        if (bridge is not null)
        {
            await bridge.DisposeAsync();
        }
    }

    private async Task<int> StartBridgeAndSocketsAsync()
    {
        bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 }, CancellationToken.None);
        serverSocket = await ConnectAsync(bridge.Uri);
        clientSocket = await ConnectAsync(bridge.Uri);
        return bridge.Uri.Port;
    }

    /// <summary>Starts the bridge again and returns once both sockets are back and their restored announcements are in place.</summary>
    private async Task RestartBridgeAsync(int port)
    {
        bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = port }, CancellationToken.None);
        await Poll.UntilAsync(
            () => serverSocket!.State == RosSocketState.Connected && clientSocket!.State == RosSocketState.Connected,
            "both sockets to reconnect",
            Limit);
        // A round trip on each socket: the bridge has handled everything restored before it.
        await serverSocket!.PingAsync();
        await clientSocket!.PingAsync();
    }

    private async Task<RosSocket> ConnectAsync(Uri uri)
    {
        var options = RosSocketOptions.Default with
        {
            AutoConnect = false,
            Log = line => output.WriteLine(line),
            Reconnect = ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(20), MaxDelay = TimeSpan.FromMilliseconds(200) },
        };
        var socket = new RosSocket(new WebSocketNetProtocol(uri), options);
        await socket.ConnectAsync().WaitAsync(Limit);
        return socket;
    }
}

namespace RosSharp.Benchmarks.EndToEnd;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Samples.Fibonacci;
using RosSharp.Samples.Fibonacci.Ros2;
using Ros1 = RosSharp.RosBridgeClient.Actions.Ros1;
using Ros1Types = RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using Ros2 = ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using Ros2Types = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

/// <summary>A bridge, a Fibonacci action server with no step delay on one socket, and a client on another.</summary>
public sealed class FibonacciSession : IAsyncDisposable
{
    private readonly List<IAsyncDisposable> owned = new();

    private FibonacciSession(SendGoal send)
    {
        Send = send;
    }

    /// <summary>How goals that did not succeed ended, with how many ended so: what the table's "lost" stands for.</summary>
    public ConcurrentDictionary<string, int> Failures { get; } = new(StringComparer.Ordinal);

    /// <summary>Sends one goal and awaits its end.</summary>
    public SendGoal Send { get; private set; }

    /// <summary>ROS 2: rosbridge's action operations, with the sample's executor.</summary>
    public static async Task<FibonacciSession> Ros2Async(ISerializer serializer)
    {
        var session = new FibonacciSession(null!);
        (RosSocket server, RosSocket client) = await session.ConnectAsync(serializer);
        var executor = new FibonacciExecutor(TimeSpan.Zero);
        var action = new Ros2.ActionServer<Ros2Types.FibonacciGoal, Ros2Types.FibonacciFeedback, Ros2Types.FibonacciResult>(
            server, "/fibonacci", executor.ExecuteAsync, validate: FibonacciExecutor.Validate);
        await action.StartAsync();
        session.owned.Insert(0, action);
        await server.PingAsync();
        var goals = new Ros2.ActionClient<Ros2Types.FibonacciGoal, Ros2Types.FibonacciFeedback, Ros2Types.FibonacciResult>(client, "/fibonacci");
        session.Send = async (order, ct) =>
        {
            var handle = await goals.SendGoalAsync(new Ros2Types.FibonacciGoal { order = order }, ct);
            var result = await handle.Result.WaitAsync(ct);
            if (!result.Succeeded)
            {
                session.Failures.AddOrUpdate($"{result.Status}: {result.Error}", 1, (_, n) => n + 1);
            }

            return result.Succeeded ? result.Result?.sequence : null;
        };
        return session;
    }

    /// <summary>ROS 1: actionlib over topics, concurrent goals, one feedback per term.</summary>
    public static async Task<FibonacciSession> Ros1Async(ISerializer serializer)
    {
        var session = new FibonacciSession(null!);
        (RosSocket server, RosSocket client) = await session.ConnectAsync(serializer);
        var action = new Ros1.ActionServer<Ros1Types.FibonacciGoal, Ros1Types.FibonacciFeedback, Ros1Types.FibonacciResult>(
            server, "/fibonacci", ExecuteRos1Async, validate: g => FibonacciSequence.Refusal(g.order));
        action.Start();
        session.owned.Insert(0, action);
        var goals = new Ros1.ActionClient<Ros1Types.FibonacciGoal, Ros1Types.FibonacciFeedback, Ros1Types.FibonacciResult>(client, "/fibonacci")
        {
            // With hundreds of goals under way each status array lists them all and is sent on every
            // change; reading that flood lags the 1 s default, and the client would take the server for gone.
            ServerTimeout = TimeSpan.FromSeconds(10),
        };
        session.owned.Insert(0, goals);
        if (!await goals.WaitForServerAsync(TimeSpan.FromSeconds(10)))
        {
            throw new TimeoutException("the ROS 1 action server never published its status");
        }

        session.Send = async (order, ct) =>
        {
            var handle = await goals.SendGoalAsync(new Ros1Types.FibonacciGoal { order = order }, ct);
            var result = await handle.Result.WaitAsync(ct);
            if (!result.Succeeded)
            {
                session.Failures.AddOrUpdate($"{result.Status}: {result.Error}", 1, (_, n) => n + 1);
            }

            return result.Succeeded ? result.Result?.sequence : null;
        };
        return session;
    }

    public async ValueTask DisposeAsync()
    {
        foreach (IAsyncDisposable item in owned)
        {
            await item.DisposeAsync();
        }
    }

    private static Task<Ros1Types.FibonacciResult> ExecuteRos1Async(Ros1.GoalContext<Ros1Types.FibonacciGoal, Ros1Types.FibonacciFeedback, Ros1Types.FibonacciResult> goal)
    {
        List<int> sequence = FibonacciSequence.Start();
        goal.PublishFeedback(new Ros1Types.FibonacciFeedback { sequence = sequence.ToArray() });
        for (int i = 1; i < goal.Goal.order; i++)
        {
            FibonacciSequence.AddNext(sequence);
            goal.PublishFeedback(new Ros1Types.FibonacciFeedback { sequence = sequence.ToArray() });
        }

        return Task.FromResult(new Ros1Types.FibonacciResult { sequence = sequence.ToArray() });
    }

    private async Task<(RosSocket Server, RosSocket Client)> ConnectAsync(ISerializer serializer)
    {
        RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        owned.Add(bridge);
        RosSocket server = await RosSocketThroughput.ConnectAsync(bridge.Uri, serializer);
        owned.Insert(0, server);
        RosSocket client = await RosSocketThroughput.ConnectAsync(bridge.Uri, serializer);
        owned.Insert(0, client);
        return (server, client);
    }
}

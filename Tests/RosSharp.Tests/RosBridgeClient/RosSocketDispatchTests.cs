namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using M = RosSharp.RosBridgeClient.MessageTypes;

/// <summary>
/// Where user code runs: never on the receive loop, and each consumer on its own queue, so a
/// handler that throws or blocks holds up nobody else.
/// </summary>
[TestKind(Kind.Integration)]
public class RosSocketDispatchTests : LoopbackSocketTest
{
    public RosSocketDispatchTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task A_handler_that_throws_or_blocks_does_not_stop_delivery_to_another_subscription(string transport)
    {
        const int Count = 20;
        await using LoopbackSession session = await StartAsync(transport);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/shared");
        using var release = new ManualResetEventSlim();
        int thrown = 0;
        var blocked = new ConcurrentQueue<string>();
        var healthy = new ConcurrentQueue<string>();
        socket.Subscribe<M.Std.String>(topic, _ =>
        {
            Interlocked.Increment(ref thrown);
            throw new InvalidOperationException("a broken handler");
        });
        socket.Subscribe<M.Std.String>(topic, message =>
        {
            release.Wait(Bound);
            blocked.Enqueue(message.data);
        });
        socket.Subscribe<M.Std.String>(topic, message => healthy.Enqueue(message.data));
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 3, "three subscriptions");

        for (int i = 0; i < Count; i++)
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = i.ToString() } }));
        }

        await Poll.UntilAsync(() => healthy.Count == Count && Volatile.Read(ref thrown) == Count, "the healthy and the throwing handler to see every message");
        Assert.Empty(blocked);
        release.Set();
        await Poll.UntilAsync(() => blocked.Count == Count, "the released handler to catch up");

        string[] expected = Enumerable.Range(0, Count).Select(i => i.ToString()).ToArray();
        Assert.Equal(expected, healthy.ToArray());
        Assert.Equal(expected, blocked.ToArray());
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task A_handler_never_runs_on_the_receive_loop(string transport)
    {
        await using LoopbackSession session = await StartAsync(transport);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string first = UniqueName.For("/first");
        string second = UniqueName.For("/second");
        using var secondArrived = new ManualResetEventSlim();
        var sawSecond = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        // If this handler ran on the receive loop, the second message could not be read while it waits.
        socket.Subscribe<M.Std.String>(first, _ => sawSecond.TrySetResult(secondArrived.Wait(Bound)));
        socket.Subscribe<M.Std.String>(second, _ => secondArrived.Set());
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 2, "two subscriptions");

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic = first, msg = new { data = "1" } }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic = second, msg = new { data = "2" } }));

        Assert.True(await sawSecond.Task.WaitAsync(Bound + Bound), "The first handler blocked delivery of the second message.");
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task A_blocking_StatusReceived_handler_does_not_stop_messages(string transport)
    {
        await using LoopbackSession session = await StartAsync(transport);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/after_status");
        using var messageArrived = new ManualResetEventSlim();
        var sawMessage = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.StatusReceived += (_, _) => sawMessage.TrySetResult(messageArrived.Wait(Bound));
        socket.Subscribe<M.Std.String>(topic, _ => messageArrived.Set());
        await bridge.WaitForOpAsync("subscribe");

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "status", level = "info", msg = "hello" }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "x" } }));

        Assert.True(await sawMessage.Task.WaitAsync(Bound + Bound), "The status handler blocked delivery of the next message.");
    }

    [Theory]
    [MemberData(nameof(TestTransports.Names), MemberType = typeof(TestTransports))]
    public async Task Nothing_arrives_after_Unsubscribe_returns(string transport)
    {
        await using LoopbackSession session = await StartAsync(transport);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/unsubscribed");
        int delivered = 0;
        var gone = new ConcurrentQueue<string>();
        string id = socket.Subscribe<M.Std.String>(topic, m => gone.Enqueue(m.data));
        socket.Subscribe<M.Std.String>(topic, _ => Interlocked.Increment(ref delivered));
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 2, "two subscriptions");

        socket.Unsubscribe(id);
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "late" } }));
        await Poll.UntilAsync(() => Volatile.Read(ref delivered) == 1, "the remaining subscription to get the message");

        Assert.Empty(gone);
        Assert.Equal(id, (await bridge.WaitForOpAsync("unsubscribe")).GetProperty("id").GetString());
    }
}

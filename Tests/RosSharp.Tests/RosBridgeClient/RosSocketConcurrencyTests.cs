namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using M = RosSharp.RosBridgeClient.MessageTypes;

/// <summary>Many threads publishing at once through one socket.</summary>
/// <remarks>A class of its own so that xUnit runs it beside the other socket tests.</remarks>
[TestKind(Kind.Integration)]
public class RosSocketConcurrencyTests : LoopbackSocketTest
{
    // Generous: these tests move megabytes, and a shared two-core machine can be slow; a pass takes a few seconds.
    private static readonly TimeSpan Generous = TimeSpan.FromSeconds(30);
    public RosSocketConcurrencyTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task Eight_threads_publishing_ten_thousand_messages_each_all_arrive_in_each_threads_order(string transport, string serializer)
    {
        const int Threads = 8;
        const int PerThread = 10_000;
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string advertisement = socket.Advertise<M.Std.String>(UniqueName.For("/flood"));
        using var start = new Barrier(Threads);

        Task[] publishers = Enumerable.Range(0, Threads).Select(thread => Task.Factory.StartNew(
            () =>
            {
                start.SignalAndWait(Generous);
                for (int i = 0; i < PerThread; i++)
                {
                    socket.Publish(advertisement, new M.Std.String { data = $"{thread}:{i}" });
                }
            },
            CancellationToken.None,
            TaskCreationOptions.LongRunning,
            TaskScheduler.Default)).ToArray();
        await Task.WhenAll(publishers).WaitAsync(Generous);
        await Poll.UntilAsync(() => bridge.CountOf("publish") == Threads * PerThread, $"{Threads * PerThread} publishes to arrive", Generous);

        var seen = Enumerable.Range(0, Threads).Select(_ => new List<int>()).ToArray();
        foreach (JsonElement publish in bridge.ReceivedOps("publish"))
        {
            string[] parts = publish.GetProperty("msg").GetProperty("data").GetString()!.Split(':');
            seen[int.Parse(parts[0])].Add(int.Parse(parts[1]));
        }

        Assert.All(seen, numbers => Assert.Equal(Enumerable.Range(0, PerThread), numbers));
        Assert.Empty(bridge.Errors);
    }
}

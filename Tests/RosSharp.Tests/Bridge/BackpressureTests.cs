namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

// Backpressure: while a subscriber's send queue is past half its bound, the bridge reads nothing
// more from the publisher whose message put it there, so TCP slows a plain publish loop to the
// subscriber's pace instead of letting it outrun the subscriber into drops.
[Collection(HeavyLoadCollection.Name)]
[TestKind(Kind.Integration)]
public class BackpressureTests
{
    private const long QueueBytes = 1024 * 1024;
    private const long HighWater = QueueBytes / 2;
    private const long LowWater = QueueBytes / 4;
    private static readonly TimeSpan Long = TimeSpan.FromSeconds(90);

    [Fact(Timeout = 180_000)]
    public async Task A_subscriber_slower_than_a_plain_publish_loop_gets_every_message_of_a_burst_sixty_times_its_queue_bound()
    {
        // 2,000 messages of 32 KB: 64 MB, past the 1 MiB queue and whatever the kernel's socket
        // buffers hold. The wait is long so that only a stall, never a loaded machine, ends it.
        const int Total = 2000;
        const int ReadsPerTurn = 8;
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxSendQueueBytes = QueueBytes, SendQueueWait = Long });
        string topic = Names.Unique("/paced");
        string payload = new('q', 32 * 1024);
        await using RawClient subscriber = await RawClient.ConnectAsync(bridge.Uri);
        await subscriber.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        Assert.Empty(await subscriber.CaughtUpAsync());
        await using RosSocket publisher = await BridgeClient.ConnectAsync(bridge.Uri);
        string publication = publisher.Advertise<Std.String>(topic);
        await publisher.CaughtUpAsync();
        long subscriberNumber = bridge.GetConnectionStatistics()[0].Number;

        // A plain loop of publish calls, as a user writes it.
        Task publishing = Task.Run(() =>
        {
            for (int n = 0; n < Total; n++)
            {
                publisher.Publish(publication, new Std.String { data = $"{n}:{payload}" });
            }
        });

        // The subscriber takes a few messages only while its queue at the bridge holds more than a
        // quarter of the bound, where a held publisher is released (or once the loop has published
        // everything): it is slower than the publisher throughout.
        var received = new List<int>(Total);
        int turnsAtTheMark = 0;
        long mostQueued = 0;
        while (received.Count < Total)
        {
            await Wait.UntilAsync(() => Queued() > LowWater || publishing.IsCompleted, "the subscriber's queue is past its low-water mark", Long);
            turnsAtTheMark += publishing.IsCompleted ? 0 : 1;
            Assert.Equal(0, Subscriber().DroppedMessages); // without backpressure, this is where it fails
            for (int i = 0; i < ReadsPerTurn && received.Count < Total; i++)
            {
                JsonElement message = await subscriber.ExpectAsync("publish", Long);
                string data = message.GetProperty("msg").Str("data")!;
                received.Add(int.Parse(data[..data.IndexOf(':')]));
            }
        }

        await Wait.ForAsync(publishing, "the publish loop", Long);
        Assert.Equal(Enumerable.Range(0, Total), received);
        Assert.All(bridge.GetConnectionStatistics(), c => Assert.Equal(0, c.DroppedMessages));

        // Paced: the queue stayed full turn after turn while the loop still had messages to publish,
        // and never grew past its high-water mark by more than the one message that took it there.
        Assert.True(turnsAtTheMark >= 20, $"the queue was past its low-water mark in only {turnsAtTheMark} turns");
        Assert.InRange(mostQueued, HighWater, HighWater + payload.Length + 1024);
        Assert.Empty(await subscriber.CaughtUpAsync());

        RosBridgeConnectionStatistics Subscriber() => bridge.GetConnectionStatistics().Single(c => c.Number == subscriberNumber);

        long Queued()
        {
            long bytes = Subscriber().QueuedBytes;
            mostQueued = Math.Max(mostQueued, bytes);
            return bytes;
        }
    }
}

namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;
using Xunit;

// Pacing a sender holds its publishes, not its whole connection: while the bridge waits for a
// stalled subscriber its publishes backed up, the same sender's service call passes and is
// answered, and the publishes still wait, in order, losing nothing.
[Collection(HeavyLoadCollection.Name)]
[TestKind(Kind.Integration)]
public class PacedSenderCallTests
{
    private const long QueueBytes = 256 * 1024;
    private const long HighWater = QueueBytes / 2;

    // The stalled case: how long the sender is paced for. A call held behind the publishes is
    // answered only after it; one that passes well within half of it.
    private static readonly TimeSpan Paced = TimeSpan.FromSeconds(60);

    [Fact(Timeout = 240_000)]
    public async Task A_service_call_from_a_sender_paced_for_a_stalled_subscriber_is_answered_while_its_publishes_wait_in_order()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxSendQueueBytes = QueueBytes, SendQueueWait = Paced });
        string topic = Names.Unique("/paced_flood");
        string service = Names.Unique("/paced_add_two_ints");
        await using RawClient stalled = await RawClient.ConnectAsync(bridge.Uri);
        await stalled.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        Assert.Empty(await stalled.CaughtUpAsync());
        long stalledNumber = bridge.GetConnectionStatistics().Single().Number;
        await using RawClient provider = await RawClient.ConnectAsync(bridge.Uri);
        await provider.SendAsync(new { op = "advertise_service", service, type = "rospy_tutorials/AddTwoInts" });
        Assert.Empty(await provider.CaughtUpAsync());
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);
        await sender.SendAsync(new { op = "advertise", topic, type = "std_msgs/String" });
        Assert.Empty(await sender.CaughtUpAsync());

        // Publishes, each once the bridge has carried out the one before (so at most one of the
        // sender's lies unread in the socket; the writer's socket send holds one it counts
        // neither queued nor sent), until the stalled subscriber's queue is past its
        // high-water mark: from then on the sender is paced (for up to a minute, since the
        // subscriber reads nothing).
        string payload = new('p', 16 * 1024);
        int published = 0;
        long before = Relayed(); // what it was sent before (the replies to its own requests)
        while (Stalled().QueuedBytes <= HighWater)
        {
            await sender.SendAsync(new { op = "publish", topic, msg = new { data = $"{published}:{payload}" } });
            published++;
            int sent = published;
            await Wait.UntilAsync(() => Relayed() - before >= sent - 1, "the bridge relays the publish", Paced / 2);
            Assert.True(published < 100_000, "the stalled subscriber's queue never filled");
        }

        // Two more, which the pacing holds: the bridge relays neither.
        int relayed = published;
        for (int n = 0; n < 2; n++, published++)
        {
            await sender.SendAsync(new { op = "publish", topic, msg = new { data = $"{published}:{payload}" } });
        }

        // The call behind them passes: the provider is asked and its answer comes back well
        // within the time the sender is paced for (held behind the publishes, it would come after).
        await sender.SendAsync(new { op = "call_service", id = "while_paced", service, args = new { a = 2, b = 3 } });
        JsonElement call = await provider.ExpectAsync("call_service", Paced / 2);
        await provider.SendAsync(new { op = "service_response", id = call.Str("id"), service, values = new { sum = 5 }, result = true });
        JsonElement response = await sender.ExpectAsync("service_response", Paced / 2);
        Assert.Equal("while_paced", response.Str("id"));
        Assert.Equal(5, response.GetProperty("values").GetProperty("sum").GetInt32());

        // Still paced: the subscriber has read nothing, so its queue is still past the mark, and
        // the publishes sent before the call still wait.
        Assert.True(Stalled().QueuedBytes > HighWater);
        Assert.InRange(Relayed() - before, relayed - 1, relayed);

        // Once it reads, it gets every publish, in order: none was dropped or reordered.
        var received = new List<int>(published);
        while (received.Count < published)
        {
            JsonElement message = await stalled.ExpectAsync("publish", Paced);
            string data = message.GetProperty("msg").Str("data")!;
            received.Add(int.Parse(data[..data.IndexOf(':')]));
        }

        Assert.Equal(Enumerable.Range(0, published), received);
        Assert.All(bridge.GetConnectionStatistics(), c => Assert.Equal(0, c.DroppedMessages));
        Assert.Empty(await stalled.CaughtUpAsync());

        // What the bridge has carried out of the sender's publishes: queued for the subscriber or sent to it.
        long Relayed()
        {
            RosBridgeConnectionStatistics stalledOne = Stalled();
            return stalledOne.QueuedMessages + stalledOne.SentMessages;
        }

        RosBridgeConnectionStatistics Stalled() => bridge.GetConnectionStatistics().Single(c => c.Number == stalledNumber);
    }
}

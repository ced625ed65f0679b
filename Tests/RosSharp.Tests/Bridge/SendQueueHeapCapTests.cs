namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Tests.Programs;
using Xunit;

// The console bridge in a process of its own, with a capped heap: a stalled subscriber's send
// queue stays bounded, so the bridge neither runs out of memory nor stops serving.
[Collection(HeavyLoadCollection.Name)]
[TestKind(Kind.Programs)]
public class SendQueueHeapCapTests
{
    [Fact(Timeout = 240_000)]
    public async Task A_stalled_subscriber_of_one_MiB_messages_cannot_take_the_bridge_past_its_heap_and_it_keeps_serving()
    {
        // The console bridge in a process of its own, its managed heap capped at 256 MiB: a send
        // queue that kept what a stalled subscriber does not read would run it out of memory
        // within the 600 MiB sent here; one bounded by 8 MiB keeps it serving. Its own process, so
        // no other test's allocations (or pooled buffers) count, and the GC, not a sample of the
        // heap, is the judge: only what the bridge holds on to can exhaust the cap. The cap leaves
        // room for the large-object heap, which is not compacted, to fragment under 1 MiB messages
        // (at 160 MiB it once ran out on a fresh clone).
        const int Total = 600;
        var heapCap = new Dictionary<string, string> { ["DOTNET_GCHeapHardLimit"] = "0x10000000" };
        await using ProgramProcess console = ProgramProcess.StartWith(heapCap, "Bridge", "RosSharp.Bridge", "--port", "0", "--send-queue-bytes", (8 * 1024 * 1024).ToString(System.Globalization.CultureInfo.InvariantCulture));
        string listening = await console.WaitForLineAsync(line => line.Contains("Listening on ws://", StringComparison.Ordinal), TimeSpan.FromSeconds(60));
        var uri = new Uri(listening[listening.IndexOf("ws://", StringComparison.Ordinal)..].Trim());
        string big = new('m', 1024 * 1024);
        string topic = Names.Unique("/images");
        await using RawClient stalled = await RawClient.ConnectAsync(uri);
        await stalled.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        Assert.Empty(await stalled.CaughtUpAsync());
        await using RawClient publisher = await RawClient.ConnectAsync(uri);
        await publisher.SendAsync(new { op = "advertise", topic, type = "std_msgs/String" });
        Assert.Empty(await publisher.CaughtUpAsync());

        for (int n = 0; n < Total; n++)
        {
            await publisher.SendAsync(new { op = "publish", topic, msg = new { data = big } });
        }

        List<JsonElement> caught;
        try
        {
            caught = await publisher.CaughtUpAsync();
        }
        catch (InvalidOperationException e)
        {
            throw new Xunit.Sdk.XunitException($"The bridge closed the publisher's connection after {Total} MiB to a stalled subscriber ({e.Message}); still running: {console.IsRunning}.\n{console.AllText}");
        }

        Assert.Empty(caught);
        Assert.True(console.IsRunning, $"The bridge exited while a stalled subscriber was sent {Total} MiB:\n" + console.AllText);

        // Still serving: a new client gets a message on another topic.
        string other = Names.Unique("/chatter");
        await using RawClient fresh = await RawClient.ConnectAsync(uri);
        await fresh.SendAsync(new { op = "subscribe", topic = other, type = "std_msgs/String" });
        Assert.Empty(await fresh.CaughtUpAsync());
        await publisher.SendAsync(new { op = "publish", topic = other, msg = new { data = "still here" } });
        JsonElement received = await fresh.ExpectAsync("publish", TimeSpan.FromSeconds(30));
        Assert.Equal("still here", received.GetProperty("msg").GetProperty("data").GetString());
        string dropped = await console.WaitForLineAsync(line => line.Contains("is not keeping up: dropped", StringComparison.Ordinal), TimeSpan.FromSeconds(30));
        Assert.Contains("send queue of 8388608 bytes was full", dropped, StringComparison.Ordinal);
    }
}

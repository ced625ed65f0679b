namespace RosSharp.Tests.Bridge;

using System;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;
using Xunit;

/// <summary>
/// Hostile input a bridge must bound before it buffers it: one message far over the limit, and
/// fragment series that claim a million slices. Alone in its collection, because it measures the
/// process's allocations.
/// </summary>
[Collection(HeavyLoadCollection.Name)]
[TestKind(Kind.Integration)]
public class BoundedInputTests
{
    [Fact]
    public async Task A_message_of_64_MiB_is_refused_while_read_without_being_buffered_and_the_connection_stays()
    {
        const long limit = 1024 * 1024;
        const int chunk = 64 * 1024;
        const int chunks = 1024;
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxMessageSize = limit });
        string topic = Names.Unique("/huge");
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "subscribe", topic });
        byte[] bytes = Enumerable.Repeat((byte)'x', chunk).ToArray();

        long before = GC.GetTotalAllocatedBytes(precise: true);
        await client.SendRepeatedAsync(bytes, chunks);
        JsonElement refused = Assert.Single(await client.CaughtUpAsync());
        long allocated = GC.GetTotalAllocatedBytes(precise: true) - before;
        await client.SendAsync(new { op = "publish", topic, msg = new { data = "small" } });

        Assert.Equal("error", refused.Str("level"));
        Assert.Contains($"{(long)chunk * chunks} bytes", refused.Str("msg"));
        Assert.Contains(limit.ToString(), refused.Str("msg"));
        Assert.True(allocated < (long)chunk * chunks / 4, $"receiving a 64 MiB message allocated {allocated} bytes");
        Assert.Equal("small", (await client.ExpectAsync("publish")).GetProperty("msg").Str("data"));
    }

    [Fact]
    public async Task Fragment_series_that_claim_a_million_slices_allocate_by_what_arrived_and_the_connection_stays()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        string topic = Names.Unique("/bombed");
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "subscribe", topic });
        await client.CaughtUpAsync();

        long before = GC.GetTotalAllocatedBytes(precise: true);
        for (int i = 0; i < 500; i++)
        {
            await client.SendAsync(new { op = "fragment", id = $"bomb {i}", data = "{", num = 0, total = 1_000_000 });
        }

        await client.CaughtUpAsync();
        long allocated = GC.GetTotalAllocatedBytes(precise: true) - before;
        await client.SendAsync(new { op = "publish", topic, msg = new { data = "small" } });

        // Allocated by total, each series would take 8 MB, 4 GB in all; by arrival, a few KB each.
        Assert.True(allocated < 16L * 1024 * 1024, $"500 series allocated {allocated} bytes");
        Assert.Equal("small", (await client.ExpectAsync("publish")).GetProperty("msg").Str("data"));
    }
}

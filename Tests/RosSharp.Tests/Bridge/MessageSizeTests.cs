namespace RosSharp.Tests.Bridge;

using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

[TestKind(Kind.Integration)]
public class MessageSizeTests
{
    private const int Limit = 4096;

    [Fact]
    public async Task A_message_over_the_size_limit_is_refused_with_a_status_and_the_connection_stays_usable()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxMessageSize = Limit });
        string topic = Names.Unique("/big");
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "subscribe", topic });

        await client.SendAsync(new { op = "publish", id = "huge", topic, msg = new { data = new string('x', 3 * Limit) } });
        JsonElement refused = Assert.Single(await client.CaughtUpAsync());
        await client.SendAsync(new { op = "publish", topic, msg = new { data = "small" } });

        Assert.Equal("error", refused.Str("level"));
        Assert.Contains(Limit.ToString(), refused.Str("msg"));
        Assert.Equal("small", (await client.ExpectAsync("publish")).GetProperty("msg").Str("data"));
    }

    [Fact]
    public async Task A_fragment_series_over_the_size_limit_is_refused_with_a_status()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxMessageSize = Limit });
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        string slice = new('x', (Limit / 2) + 1);

        await client.SendAsync(new { op = "fragment", id = "big", data = slice, num = 0, total = 3 });
        await client.SendAsync(new { op = "fragment", id = "big", data = slice, num = 1, total = 3 });

        JsonElement refused = Assert.Single(await client.CaughtUpAsync());
        Assert.Equal("big", refused.Str("id"));
        Assert.Contains("maximum message size", refused.Str("msg"));
    }
}

namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Text;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// <c>fragment</c>s both ways, in the shapes rosbridge_library's protocol.py, fragmentation.py
/// and defragmentation.py give them.
/// </summary>
[TestKind(Kind.Integration)]
public class FragmentTests
{
    [Fact]
    public async Task Fragments_in_order_are_reassembled_into_whatever_operation_they_carry()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        string topic = Names.Unique("/fragmented");
        await using RosSocket listener = await BridgeClient.ConnectAsync(bridge.Uri);
        var received = new Inbox<string>();
        listener.Subscribe<Std.String>(topic, m => received.Add(m.data));
        await listener.CaughtUpAsync();
        await using RawClient talker = await RawClient.ConnectAsync(bridge.Uri);

        // defragmentation.py hands the joined text to protocol.incoming, so any op may come in pieces.
        await SendInFragmentsAsync(talker, "adv", JsonSerializer.Serialize(new { op = "advertise", topic, type = "std_msgs/String" }), 3);
        await SendInFragmentsAsync(talker, "pub", JsonSerializer.Serialize(new { op = "publish", topic, msg = new { data = "put back together" } }), 3);

        Assert.Equal("put back together", await received.NextAsync());
        Assert.Empty(await talker.CaughtUpAsync());
    }

    [Fact]
    public async Task Fragments_out_of_order_are_refused_because_rosbridge_joins_them_as_they_arrive()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        string topic = Names.Unique("/fragmented");
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "subscribe", topic });
        string whole = JsonSerializer.Serialize(new { op = "publish", topic, msg = new { data = "out of order" } });
        List<string> slices = Thirds(whole);

        await client.SendAsync(new { op = "fragment", id = "f1", data = slices[1], num = 1, total = 3 });
        await client.SendAsync(new { op = "fragment", id = "f1", data = slices[0], num = 0, total = 3 });
        await client.SendAsync(new { op = "fragment", id = "f1", data = slices[2], num = 2, total = 3 });

        List<JsonElement> replies = await client.CaughtUpAsync();
        Assert.Contains(replies, r => r.Str("op") == "status" && r.Str("msg")!.Contains("slice 1 where slice 0 was due", StringComparison.Ordinal));
        Assert.DoesNotContain(replies, r => r.Str("op") == "publish");
    }

    [Fact]
    public async Task A_message_over_the_bridges_fragment_size_goes_out_as_rosbridge_fragments_it()
    {
        const int Size = 100;
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, FragmentSize = Size });
        string topic = Names.Unique("/big");
        // One connection that hears its own publish: the bridge handles its messages in order, and
        // a probe's reply would come in fragments too.
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "subscribe", topic });
        string text = string.Concat(Enumerable.Repeat("héllo \"wörld\" ✓ 🤖 ", 30));

        await client.SendAsync(new { op = "publish", topic, msg = new { data = text } });
        (string joined, List<JsonElement> fragments) = await ReceiveSeriesAsync(client);

        // A publish has no id: fragmentation.py names the series by the integer 0.
        Assert.All(fragments, f => Assert.Equal("0", f.GetProperty("id").GetRawText()));
        Assert.Equal(Enumerable.Range(0, fragments.Count), fragments.Select(f => f.GetProperty("num").GetInt32()));
        Assert.All(fragments, f => Assert.Equal(PythonTotal(joined.Length, Size), f.GetProperty("total").GetRawText()));
        Assert.All(fragments.SkipLast(1), f => Assert.InRange(f.Str("data")!.Length, Size, Size + 1));
        Assert.Equal((joined.Length + Size - 1) / Size, fragments.Count);
        using JsonDocument whole = JsonDocument.Parse(joined);
        Assert.Equal("publish", whole.RootElement.Str("op"));
        Assert.Equal(text, whole.RootElement.GetProperty("msg").Str("data"));
    }

    [Fact]
    public async Task A_fragment_size_in_any_message_applies_to_the_whole_connection_from_then_on()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, FragmentSize = null });
        string topic = Names.Unique("/sized");
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "subscribe", topic });
        string text = new('x', 300);

        // Nothing set: whole.
        await client.SendAsync(new { op = "publish", topic, msg = new { data = text } });
        Assert.Equal(text, (await client.ExpectAsync("publish")).GetProperty("msg").Str("data"));

        // protocol.py takes fragment_size from whatever op carries it, here an advertise.
        await client.SendAsync(new { op = "advertise", topic, type = "std_msgs/String", fragment_size = 64 });
        await client.SendAsync(new { op = "publish", topic, msg = new { data = text } });
        (string joined, List<JsonElement> fragments) = await ReceiveSeriesAsync(client);
        Assert.Equal(text, JsonDocument.Parse(joined).RootElement.GetProperty("msg").Str("data"));
        Assert.True(fragments.Count >= 5);

        // A reply carries the request's id, and so do its fragments.
        await client.SendAsync(new { op = "call_service", id = "call:" + text, service = Names.Unique("/nobody") });
        (string reply, List<JsonElement> replyFragments) = await ReceiveSeriesAsync(client);
        Assert.All(replyFragments, f => Assert.Equal("call:" + text, f.Str("id")));
        Assert.Equal("service_response", JsonDocument.Parse(reply).RootElement.Str("op"));

        // A fragment_size of null turns it off again, as None does there.
        await client.SendAsync(new { op = "advertise", topic, type = "std_msgs/String", fragment_size = (int?)null });
        await client.SendAsync(new { op = "publish", topic, msg = new { data = text } });
        Assert.Equal(text, (await client.ExpectAsync("publish")).GetProperty("msg").Str("data"));
    }

    [Fact]
    public async Task A_fragment_size_that_is_not_a_positive_integer_is_refused_and_changes_nothing()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, FragmentSize = null });
        string topic = Names.Unique("/sized");
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "subscribe", topic });

        await client.SendAsync(new { op = "subscribe", topic = Names.Unique("/other"), fragment_size = 0 });
        await client.SendAsync(new { op = "subscribe", topic = Names.Unique("/other"), fragment_size = "10" });
        List<JsonElement> refusals = await client.CaughtUpAsync();
        await client.SendAsync(new { op = "publish", topic, msg = new { data = new string('x', 300) } });

        Assert.Equal(2, refusals.Count);
        Assert.All(refusals, r => Assert.Contains("fragment_size", r.Str("msg")));
        Assert.Equal(new string('x', 300), (await client.ExpectAsync("publish")).GetProperty("msg").Str("data"));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task RosSocket_reassembles_what_the_bridge_fragments_and_the_bridge_what_RosSocket_fragments(string serializer)
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, FragmentSize = 50 });
        string topic = Names.Unique("/both_ways");
        RosSocketOptions small = RosSocketOptions.Default with { Serializer = SerializerCases.ByName(serializer), FragmentSize = 40 };
        await using RosSocket listener = new(new RosSharp.RosBridgeClient.Protocols.WebSocketNetProtocol(bridge.Uri), small);
        await using RosSocket talker = new(new RosSharp.RosBridgeClient.Protocols.WebSocketNetProtocol(bridge.Uri), small);
        await Wait.ForAsync(Task.WhenAll(listener.ConnectAsync(), talker.ConnectAsync()), "two connections");
        var received = new Inbox<string>();
        listener.Subscribe<Std.String>(topic, m => received.Add(m.data));
        await listener.CaughtUpAsync();
        string advertisement = talker.Advertise<Std.String>(topic);
        string[] texts = { string.Concat(Enumerable.Repeat("héllo \"wörld\" ✓ 🤖 ", 20)), "short", new string('z', 5000) };

        foreach (string text in texts)
        {
            await Wait.ForAsync(talker.PublishAsync(advertisement, new Std.String { data = text }).AsTask(), "a publish");
        }

        Assert.Equal(texts, await received.TakeAsync(texts.Length));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Subscribe_with_a_fragment_size_of_100_gets_a_5000_character_message_and_every_reply_after_it(string serializer)
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        string topic = Names.Unique("/subscribed_small");
        await using RosSocket listener = await BridgeClient.ConnectAsync(bridge.Uri, serializer == "newtonsoft" ? SerializerEnum.Newtonsoft_JSON : SerializerEnum.Microsoft);
        var received = new Inbox<string>();
        listener.Subscribe<Std.String>(topic, m => received.Add(m.data), fragment_size: 100);
        // The probe's reply now comes in fragments too: fragment_size holds for the whole connection.
        await listener.CaughtUpAsync();
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri);
        string advertisement = talker.Advertise<Std.String>(topic);
        string text = new('x', 5000);

        await Wait.ForAsync(talker.PublishAsync(advertisement, new Std.String { data = text }).AsTask(), "a publish");

        Assert.Equal(text, await received.NextAsync());
        // Two series reached the listener, the probe's reply and the publish; none reached the talker.
        Assert.Equal(new long[] { 2, 0 }, bridge.GetConnectionStatistics().Select(c => c.FragmentedMessages));
    }

    /// <summary>Python 3's <c>(len - 1) / size + 1</c> as <c>json.dumps</c> writes it.</summary>
    private static string PythonTotal(int length, int size)
    {
        string text = (((length - 1) / (double)size) + 1).ToString("R", CultureInfo.InvariantCulture);
        return text.Contains('.', StringComparison.Ordinal) ? text : text + ".0";
    }

    private static List<string> Thirds(string whole) =>
        Enumerable.Range(0, 3).Select(i => whole.Substring(i * whole.Length / 3, ((i + 1) * whole.Length / 3) - (i * whole.Length / 3))).ToList();

    private static async Task SendInFragmentsAsync(RawClient client, string id, string whole, int parts)
    {
        List<string> slices = Thirds(whole);
        for (int num = 0; num < parts; num++)
        {
            await client.SendAsync(new { op = "fragment", id, data = slices[num], num, total = parts });
        }
    }

    /// <summary>Reads one whole fragment series; returns the joined text and the fragments.</summary>
    private static async Task<(string Joined, List<JsonElement> Fragments)> ReceiveSeriesAsync(RawClient client)
    {
        var fragments = new List<JsonElement>();
        var joined = new StringBuilder();
        while (true)
        {
            JsonElement fragment = await client.ExpectAsync("fragment");
            fragments.Add(fragment);
            joined.Append(fragment.Str("data"));
            if (fragments.Count >= (int)Math.Floor(fragment.GetProperty("total").GetDouble()))
            {
                return (joined.ToString(), fragments);
            }
        }
    }
}

namespace RosSharp.Tests.Bridge;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

[TestKind(Kind.Integration)]
public class TopicRelayTests : IClassFixture<BridgeFixture>
{
    private readonly BridgeFixture bridge;

    public TopicRelayTests(BridgeFixture bridge)
    {
        this.bridge = bridge;
    }

    [Theory]
    [InlineData(SerializerEnum.Microsoft)]
    [InlineData(SerializerEnum.Newtonsoft_JSON)]
    public async Task Every_subscriber_of_three_clients_gets_each_publishers_messages_in_order_including_its_own(SerializerEnum serializer)
    {
        string topic = Names.Unique("/chatter");
        const int PerPublisher = 40;
        await using RosSocket a = await BridgeClient.ConnectAsync(bridge.Uri, serializer);
        await using RosSocket b = await BridgeClient.ConnectAsync(bridge.Uri, serializer);
        await using RosSocket c = await BridgeClient.ConnectAsync(bridge.Uri, serializer);
        var inboxes = new[] { new Inbox<string>(), new Inbox<string>(), new Inbox<string>() };
        RosSocket[] sockets = { a, b, c };
        for (int i = 0; i < sockets.Length; i++)
        {
            Inbox<string> inbox = inboxes[i];
            sockets[i].Subscribe<Std.String>(topic, m => inbox.Add(m.data));
            await sockets[i].CaughtUpAsync();
        }

        string fromA = a.Advertise<Std.String>(topic);
        string fromB = b.Advertise<Std.String>(topic);
        for (int n = 0; n < PerPublisher; n++)
        {
            a.Publish(fromA, new Std.String { data = $"a:{n}" });
            b.Publish(fromB, new Std.String { data = $"b:{n}" });
        }

        foreach (Inbox<string> inbox in inboxes)
        {
            List<string> received = await inbox.TakeAsync(2 * PerPublisher);
            Assert.Equal(Enumerable.Range(0, PerPublisher).Select(n => $"a:{n}"), received.Where(m => m.StartsWith("a:")));
            Assert.Equal(Enumerable.Range(0, PerPublisher).Select(n => $"b:{n}"), received.Where(m => m.StartsWith("b:")));
        }
    }

    [Fact]
    public async Task A_client_subscribed_twice_to_a_topic_gets_each_message_once()
    {
        string topic = Names.Unique("/twice");
        await using RawClient listener = await RawClient.ConnectAsync(bridge.Uri);
        await listener.SendAsync(new { op = "subscribe", id = "s1", topic, type = "std_msgs/String" });
        await listener.SendAsync(new { op = "subscribe", id = "s2", topic, type = "std_msgs/String" });
        Assert.Empty(await listener.CaughtUpAsync());
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri);
        string id = talker.Advertise<Std.String>(topic);
        talker.Publish(id, new Std.String { data = "one" });
        talker.Publish(id, new Std.String { data = "two" });

        JsonElement first = await listener.ExpectAsync("publish");
        JsonElement second = await listener.ExpectAsync("publish");

        Assert.Equal(topic, first.Str("topic"));
        Assert.Equal("one", first.GetProperty("msg").Str("data"));
        Assert.Equal("two", second.GetProperty("msg").Str("data"));
    }

    [Fact]
    public async Task Unsubscribing_one_id_keeps_the_others_and_unsubscribing_without_an_id_ends_them_all()
    {
        string topic = Names.Unique("/unsub");
        await using RawClient listener = await RawClient.ConnectAsync(bridge.Uri);
        await listener.SendAsync(new { op = "subscribe", id = "s1", topic });
        await listener.SendAsync(new { op = "subscribe", id = "s2", topic });
        await listener.SendAsync(new { op = "unsubscribe", id = "s1", topic });
        await listener.SendAsync(new { op = "publish", topic, msg = new { data = "still here" } });
        Assert.Equal("still here", (await listener.ExpectAsync("publish")).GetProperty("msg").Str("data"));

        await listener.SendAsync(new { op = "unsubscribe", topic });
        await listener.SendAsync(new { op = "publish", topic, msg = new { data = "gone" } });

        Assert.Empty(await listener.CaughtUpAsync());
    }

    [Fact]
    public async Task A_late_subscriber_gets_the_last_latched_message_and_only_that()
    {
        string topic = Names.Unique("/latched");
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri);
        var own = new Inbox<string>();
        talker.Subscribe<Std.String>(topic, m => own.Add(m.data));
        string id = talker.Advertise<Std.String>(topic, latch: true);
        talker.Publish(id, new Std.String { data = "first" });
        talker.Publish(id, new Std.String { data = "last" });
        Assert.Equal(new[] { "first", "last" }, await own.TakeAsync(2));

        await using RawClient late = await RawClient.ConnectAsync(bridge.Uri);
        await late.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        List<JsonElement> received = await late.CaughtUpAsync();

        JsonElement latched = Assert.Single(received);
        Assert.Equal("publish", latched.Str("op"));
        Assert.Equal("last", latched.GetProperty("msg").Str("data"));
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public async Task A_throttled_subscription_gets_at_most_one_message_per_interval_and_the_newest_last(bool alsoWithALongQueue)
    {
        string topic = Names.Unique("/throttled");
        const int ThrottleMs = 300;
        const int Published = 60;
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri);
        await using RosSocket listener = await BridgeClient.ConnectAsync(bridge.Uri);
        var throttled = new Inbox<(int Value, long At)>();
        var clock = Stopwatch.StartNew();
        listener.Subscribe<Std.Int32>(topic, m => throttled.Add((m.data, clock.ElapsedMilliseconds)), throttle_rate: ThrottleMs, queue_length: 1);
        if (alsoWithALongQueue)
        {
            // rosbridge's subscribe.py gives a client's subscriptions to one topic the smallest
            // queue_length of them all, so a second one asking for 100 changes nothing.
            listener.Subscribe<Std.Int32>(topic, _ => { }, throttle_rate: ThrottleMs, queue_length: 100);
        }

        await listener.CaughtUpAsync();
        string id = talker.Advertise<Std.Int32>(topic);

        long started = clock.ElapsedMilliseconds;
        for (int n = 0; n < Published; n++)
        {
            await talker.PublishAsync(id, new Std.Int32 { data = n });
        }

        await talker.CaughtUpAsync();
        long publishing = clock.ElapsedMilliseconds - started;
        var received = new List<(int Value, long At)>();
        do
        {
            received.Add(await throttled.NextAsync());
        }
        while (received[^1].Value != Published - 1);

        // The first goes at once; then one per interval, each the newest waiting.
        Assert.Equal(0, received[0].Value);
        Assert.True(received.Count <= 2 + (publishing / ThrottleMs), $"{received.Count} messages in {publishing} ms of publishing");
        Assert.True(received[^1].At - received[0].At >= ThrottleMs * 0.5, "the newest came about an interval after the first, not with it");
        Assert.Equal(received.Select(r => r.Value).OrderBy(v => v), received.Select(r => r.Value));
    }

    [Fact]
    public async Task Subscribing_with_another_type_than_the_advertised_one_is_refused_with_both_types_named()
    {
        string topic = Names.Unique("/typed");
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri);
        talker.Advertise<Std.String>(topic);
        await talker.CaughtUpAsync();
        await using RawClient listener = await RawClient.ConnectAsync(bridge.Uri);
        await listener.SendAsync(new { op = "subscribe", id = "wrong-type", topic, type = "std_msgs/Int32" });

        JsonElement status = Assert.Single(await listener.CaughtUpAsync());

        Assert.Equal("status", status.Str("op"));
        Assert.Equal("error", status.Str("level"));
        Assert.Equal("wrong-type", status.Str("id"));
        Assert.Contains("std_msgs/String", status.Str("msg"));
        Assert.Contains("std_msgs/Int32", status.Str("msg"));
    }

    [Fact]
    public async Task A_second_advertise_with_another_type_is_refused_and_the_client_hears_it_as_a_status()
    {
        string topic = Names.Unique("/typed");
        await using RosSocket first = await BridgeClient.ConnectAsync(bridge.Uri);
        first.Advertise<Std.String>(topic);
        await first.CaughtUpAsync();
        await using RosSocket second = await BridgeClient.ConnectAsync(bridge.Uri);
        var statuses = new Inbox<RosStatusMessage>();
        second.StatusReceived += (_, status) => statuses.Add(status);

        second.Advertise<Std.Int32>(topic);

        RosStatusMessage refused = await statuses.NextAsync();
        Assert.Equal("error", refused.Level);
        Assert.Contains("std_msgs/String", refused.Text);
        Assert.Contains("std_msgs/Int32", refused.Text);
    }

    [Fact]
    public async Task Ros1_and_ros2_spellings_of_one_type_name_the_same_topic_type()
    {
        string topic = Names.Unique("/spelling");
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri);
        string id = talker.Advertise<ros2::RosSharp.RosBridgeClient.MessageTypes.Std.String>(topic);
        await talker.CaughtUpAsync();
        await using RawClient listener = await RawClient.ConnectAsync(bridge.Uri);
        await listener.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        Assert.Empty(await listener.CaughtUpAsync());

        talker.Publish(id, new ros2::RosSharp.RosBridgeClient.MessageTypes.Std.String { data = "hello" });

        Assert.Equal("hello", (await listener.ExpectAsync("publish")).GetProperty("msg").Str("data"));
    }

    [Fact]
    public async Task A_subscriber_that_stops_reading_does_not_hold_up_the_others()
    {
        string topic = Names.Unique("/flood");
        const int Count = 400;
        string payload = new('x', 64 * 1024);
        await using RawClient stalled = await RawClient.ConnectAsync(bridge.Uri);
        await stalled.SendAsync(new { op = "subscribe", topic });
        Assert.Empty(await stalled.CaughtUpAsync());
        await using RosSocket reader = await BridgeClient.ConnectAsync(bridge.Uri);
        var received = new Inbox<int>();
        reader.Subscribe<Std.String>(topic, m => received.Add(m.data.Length));
        await reader.CaughtUpAsync();
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri);
        string id = talker.Advertise<Std.String>(topic);

        // About 26 MB: far more than the stalled client's socket buffers hold, so its writer blocks.
        for (int n = 0; n < Count; n++)
        {
            await talker.PublishAsync(id, new Std.String { data = payload });
        }

        Assert.Equal(Count, (await received.TakeAsync(Count)).Count);
    }
}

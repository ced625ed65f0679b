namespace RosSharp.Tests.RealRos1;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using StdString = RosSharp.RosBridgeClient.MessageTypes.Std.String;

// Topics through the real ROS 1 rosbridge_server: each test is a row of the table in which our
// embedded bridge was more lenient than the real one. Publisher and subscriber are both ours, on
// separate connections, so every message crosses a real ROS publisher and subscriber.
[TestKind(Kind.RealRos)]
public class RealRos1TopicTests
{
    private static readonly TimeSpan Connected = TimeSpan.FromSeconds(15);
    private readonly ITestOutputHelper output;

    public RealRos1TopicTests(ITestOutputHelper output) => this.output = output;

    [RealRos1Fact]
    public async Task Five_thousand_back_to_back_publishes_with_the_default_advertise_and_subscribe_all_arrive_in_order()
    {
        // The real bridge makes `queue_size` the ROS publisher's queue and `queue_length` the
        // subscriber's: sent as 1, 5,000 publishes lost 1,250 and a 2,000 burst reached 792.
        const int Count = 5_000;
        string topic = UniqueName.For("/rossharp_burst");
        await using RosSocket subscriber = await RealRos1.ConnectAsync(output);
        await using RosSocket publisher = await RealRos1.ConnectAsync(output);
        var received = new ConcurrentQueue<string>();
        subscriber.Subscribe<StdString>(topic, message => received.Enqueue(message.data));
        string id = publisher.Advertise<StdString>(topic);
        await RealRos1.PublishUntilReceivedAsync(publisher, id, received, "probe", Connected);

        for (int i = 0; i < Count; i++)
        {
            publisher.Publish(id, new StdString { data = $"burst {i}" });
        }

        string[] burst = await WaitForAsync(received, "burst ", Count, TimeSpan.FromSeconds(40));
        Assert.Equal(Enumerable.Range(0, Count).Select(i => $"burst {i}"), burst);
    }

    [RealRos1Fact]
    public async Task Unadvertise_takes_the_publisher_off_the_ROS_graph()
    {
        // The real bridge removes only the advertisement whose id matches the advertise id.
        string topic = UniqueName.For("/rossharp_unadvertise");
        await using RosSocket publisher = await RealRos1.ConnectAsync(output);
        string id = publisher.Advertise<StdString>(topic);
        await UntilAsync(() => RealRos1.HasPublisherAsync(topic), expected: true, TimeSpan.FromSeconds(10), $"the master to list a publisher of {topic}");

        publisher.Unadvertise(id);

        // rosbridge keeps an unused ROS publisher for 10 s before unregistering it.
        await UntilAsync(() => RealRos1.HasPublisherAsync(topic), expected: false, TimeSpan.FromSeconds(30), $"the master to drop the publisher of {topic}");
    }

    [RealRos1Fact]
    public async Task A_subscription_with_fragment_size_100_gets_a_5000_character_message_whole()
    {
        // The real bridge's fragments carry `total` as a float and, for a publish, the id 0.
        string topic = UniqueName.For("/rossharp_fragments");
        string text = string.Concat(Enumerable.Range(0, 500).Select(i => $"{i % 10}abcdefghi"));
        await using RosSocket subscriber = await RealRos1.ConnectAsync(output);
        await using RosSocket publisher = await RealRos1.ConnectAsync(output);
        var received = new ConcurrentQueue<string>();
        subscriber.Subscribe<StdString>(topic, message => received.Enqueue(message.data), fragment_size: 100);
        string id = publisher.Advertise<StdString>(topic);

        await RealRos1.PublishUntilReceivedAsync(publisher, id, received, text, Connected);

        Assert.Equal(5_000, text.Length);
        Assert.Contains(text, received);
    }

    [RealRos1Fact]
    public async Task Fragments_of_7_characters_cut_through_the_escapes_of_non_ASCII_text_and_it_arrives_whole()
    {
        // The real bridge writes its JSON with Python's ensure_ascii ("\u00e9", "\ud83e\udd16") and
        // slices that text: 7 characters cut inside escapes and between a pair's halves.
        string topic = UniqueName.For("/rossharp_escaped_fragments");
        string text = string.Concat(Enumerable.Range(0, 40).Select(i => $"{i} é ✓ 🤖 \"q\" "));
        await using RosSocket subscriber = await RealRos1.ConnectAsync(output);
        await using RosSocket publisher = await RealRos1.ConnectAsync(output);
        var received = new ConcurrentQueue<string>();
        subscriber.Subscribe<StdString>(topic, message => received.Enqueue(message.data), fragment_size: 7);
        string id = publisher.Advertise<StdString>(topic);

        await RealRos1.PublishUntilReceivedAsync(publisher, id, received, text, Connected);

        Assert.Contains(text, received);
    }

    [RealRos1Theory]
    [InlineData("cbor")]
    [InlineData("png")]
    public async Task A_compressed_subscription_gets_the_same_messages_as_a_json_one(string compression)
    {
        const int Count = 50;
        string topic = UniqueName.For("/rossharp_compressed");
        await using RosSocket plain = await RealRos1.ConnectAsync(output);
        await using RosSocket compressed = await RealRos1.ConnectAsync(output);
        await using RosSocket publisher = await RealRos1.ConnectAsync(output);
        var viaJson = new ConcurrentQueue<string>();
        var viaCompression = new ConcurrentQueue<string>();
        plain.Subscribe<StdString>(topic, message => viaJson.Enqueue(message.data));
        compressed.Subscribe<StdString>(topic, message => viaCompression.Enqueue(message.data), compression: compression);
        string id = publisher.Advertise<StdString>(topic);
        await RealRos1.PublishUntilReceivedAsync(publisher, id, viaJson, "probe", Connected);
        await RealRos1.PublishUntilReceivedAsync(publisher, id, viaCompression, "probe", Connected);

        for (int i = 0; i < Count; i++)
        {
            publisher.Publish(id, new StdString { data = $"message {i} \"quoted\" ünïcödé" });
        }

        string[] json = await WaitForAsync(viaJson, "message ", Count, TimeSpan.FromSeconds(20));
        string[] decoded = await WaitForAsync(viaCompression, "message ", Count, TimeSpan.FromSeconds(20));
        Assert.Equal(json, decoded);
    }

    [RealRos1Fact]
    public async Task An_idle_connection_stays_up_as_the_real_bridge_answers_the_keep_alive_probes()
    {
        // The probe is a call to a service nobody offers; rosbridge_server refuses it at once.
        var protocol = new CountingProtocol(new WebSocketNetProtocol(RealRos1.Uri!), "/rossharp/ping/");
        RosSocketOptions options = TestTransports.Options("microsoft", output) with
        {
            KeepAlive = new KeepAliveOptions { Interval = TimeSpan.FromMilliseconds(300), Timeout = TimeSpan.FromSeconds(1) },
        };
        await using var idle = new RosSocket(protocol, options);
        int lost = 0;
        idle.ConnectionLost += (_, _) => Interlocked.Increment(ref lost);
        await idle.ConnectAsync().WaitAsync(Poll.DefaultTimeout);

        // Silence from our side, so every interval is a probe the bridge must answer in time.
        await Poll.UntilAsync(() => protocol.SentCounted >= 6 || Volatile.Read(ref lost) > 0, "six keep-alive probes");

        Assert.Equal(0, Volatile.Read(ref lost));
        Assert.Equal(RosSocketState.Connected, idle.State);
    }

    /// <summary>ROS 1 connects a publisher to a subscriber some time after both exist: publish <paramref name="text"/> until it arrives.</summary>
    private static async Task<string[]> WaitForAsync(ConcurrentQueue<string> received, string prefix, int count, TimeSpan timeout)
    {
        string[] Seen() => received.Where(m => m.StartsWith(prefix, StringComparison.Ordinal)).ToArray();
        try
        {
            await Poll.UntilAsync(() => Seen().Length >= count, $"{count} messages", timeout);
        }
        catch (TimeoutException)
        {
            Assert.Fail($"{Seen().Length} of {count} messages arrived within {timeout.TotalSeconds} s");
        }

        return Seen();
    }

    private static async Task UntilAsync(Func<Task<bool>> probe, bool expected, TimeSpan timeout, string what)
    {
        DateTime deadline = DateTime.UtcNow + timeout;
        while (await probe() != expected)
        {
            Assert.True(DateTime.UtcNow < deadline, $"gave up waiting for {what} after {timeout.TotalSeconds} s");
            await Task.Delay(250);
        }
    }
}

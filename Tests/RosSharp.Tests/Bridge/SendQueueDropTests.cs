namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using System.Text.RegularExpressions;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

// What a client's send queue does under a burst: a client that reads loses nothing; one that
// stops reading loses topic messages by its subscriptions' queue_length, is told how many, and
// never loses a reply or a result.
[Collection(HeavyLoadCollection.Name)]
[TestKind(Kind.Integration)]
public class SendQueueDropTests
{
    private const string FibonacciType = "action_tutorials_interfaces/action/Fibonacci";
    private static readonly TimeSpan Long = TimeSpan.FromSeconds(60);
    private static readonly string Payload = new('p', 4000);

    [Fact]
    public async Task A_burst_of_fifty_thousand_messages_reaches_a_subscriber_that_reads_as_fast_as_it_can_with_none_lost()
    {
        const int Total = 50_000;
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        string topic = Names.Unique("/burst");
        await using RawClient subscriber = await RawClient.ConnectAsync(bridge.Uri);
        await subscriber.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        Assert.Empty(await subscriber.CaughtUpAsync());
        await using RosSocket publisher = await BridgeClient.ConnectAsync(bridge.Uri);
        string publication = publisher.Advertise<Std.String>(topic);
        await publisher.CaughtUpAsync();

        // Reads from before the first publish, as fast as it parses.
        Task<int> reading = Task.Run(async () =>
        {
            int inOrder = 0;
            while (inOrder < Total)
            {
                JsonElement message = await subscriber.ExpectAsync("publish", Long);
                Assert.Equal(inOrder.ToString(), message.GetProperty("msg").Str("data"));
                inOrder++;
            }

            return inOrder;
        });

        // A plain loop of publish calls, as a user writes it: the burst comes as fast as the client sends.
        for (int n = 0; n < Total; n++)
        {
            publisher.Publish(publication, new Std.String { data = n.ToString() });
        }

        Assert.Equal(Total, await Wait.ForAsync(reading, "every message of the burst", Long));
        Assert.All(bridge.GetConnectionStatistics(), c => Assert.Equal(0, c.DroppedMessages));
    }

    [Fact]
    public async Task A_subscriber_that_stops_reading_keeps_its_newest_queue_length_messages_and_hears_the_count_in_status_warnings()
    {
        var log = new RecordingLoggerProvider();
        using ILoggerFactory loggers = LoggerFactory.Create(logging => logging.AddProvider(log));
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions
        {
            Port = 0,
            MaxSendQueueBytes = 256 * 1024,
            RepeatedWarningInterval = TimeSpan.FromMilliseconds(200),
            LoggerFactory = loggers,
        });
        string topic = Names.Unique("/stalled");

        // Both stop reading once subscribed; neither sets a throttle_rate.
        await using RawClient latest = await RawClient.ConnectAsync(bridge.Uri);
        await latest.SendAsync(new { op = "set_level", level = "warning" });
        await latest.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String", queue_length = 5 });
        Assert.Empty(await latest.CaughtUpAsync());
        await using RawClient unqueued = await RawClient.ConnectAsync(bridge.Uri);
        await unqueued.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        Assert.Empty(await unqueued.CaughtUpAsync());
        await using RawClient publisher = await RawClient.ConnectAsync(bridge.Uri);
        await publisher.SendAsync(new { op = "advertise", topic, type = "std_msgs/String" });
        Assert.Empty(await publisher.CaughtUpAsync());

        int published = await FloodUntilDroppingAsync(bridge, publisher, topic, 0, new[] { 0, 1 }, 500);
        Assert.Empty(await publisher.CaughtUpAsync()); // every publish is queued to both by now
        IReadOnlyList<RosBridgeConnectionStatistics> stats = bridge.GetConnectionStatistics();
        long latestDropped = stats[0].DroppedMessages;
        long unqueuedDropped = stats[1].DroppedMessages;

        (List<int> latestReceived, long told) = await ReadAllAsync(latest, published, latestDropped);
        (List<int> unqueuedReceived, long toldUnqueued) = await ReadAllAsync(unqueued, published, 0);

        // Nothing lost unaccounted, nothing out of order, and the client told each drop once.
        Assert.Equal(published, latestReceived.Count + latestDropped);
        Assert.Equal(published, unqueuedReceived.Count + unqueuedDropped);
        Assert.Equal(latestReceived.OrderBy(n => n), latestReceived);
        Assert.Equal(unqueuedReceived.OrderBy(n => n), unqueuedReceived);
        Assert.Equal(latestDropped, told);
        Assert.Equal(0, toldUnqueued); // it never asked for warnings (rosbridge's default level is error)
        Assert.Equal(latestDropped, bridge.GetConnectionStatistics()[0].DroppedMessages);

        // queue_length 5 applies without a throttle_rate: what waited at the end was its newest 5;
        // without one, the newest that fit in 256 KiB (some 60 of these messages).
        Assert.Equal(Enumerable.Range(published - 5, 5), latestReceived.TakeLast(5));
        Assert.Equal(5, TrailingRun(latestReceived));
        Assert.InRange(TrailingRun(unqueuedReceived), 30, 70);
        Assert.Contains(log.Warnings, line => line.Contains("Client 1 ") && line.Contains("is not keeping up"));
        Assert.Contains(log.Warnings, line => line.Contains("Client 2 ") && line.Contains("is not keeping up"));
    }

    [Fact(Timeout = 240_000)]
    public async Task A_stalled_subscriber_holds_a_publisher_back_once_for_the_bounded_wait_then_drops_while_a_reading_subscriber_loses_nothing()
    {
        // The wait is long enough that the reading subscriber, however loaded the machine, always
        // comes down in time; the stalled one is waited for once, then given up on: were it waited
        // for on every message, the flood below (thousands of messages) would not end in time.
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions
        {
            Port = 0,
            MaxSendQueueBytes = 256 * 1024,
            SendQueueWait = TimeSpan.FromSeconds(5),
            RepeatedWarningInterval = TimeSpan.FromMilliseconds(200),
        });
        string topic = Names.Unique("/half_stalled");
        await using RawClient stalled = await RawClient.ConnectAsync(bridge.Uri);
        await stalled.SendAsync(new { op = "set_level", level = "warning" });
        await stalled.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        Assert.Empty(await stalled.CaughtUpAsync());
        await using RawClient reading = await RawClient.ConnectAsync(bridge.Uri);
        await reading.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        Assert.Empty(await reading.CaughtUpAsync());
        await using RawClient publisher = await RawClient.ConnectAsync(bridge.Uri);
        await publisher.SendAsync(new { op = "advertise", topic, type = "std_msgs/String" });
        Assert.Empty(await publisher.CaughtUpAsync());

        var read = new List<int>();
        var last = new TaskCompletionSource<int>(TaskCreationOptions.RunContinuationsAsynchronously);
        Task readingAll = Task.Run(async () =>
        {
            while (!last.Task.IsCompleted || read.LastOrDefault(-1) != last.Task.Result)
            {
                JsonElement message = await reading.ExpectAsync("publish", Long);
                string data = message.GetProperty("msg").Str("data")!;
                read.Add(int.Parse(data[..data.IndexOf(':')]));
            }
        });

        int published = await FloodUntilDroppingAsync(bridge, publisher, topic, 0, new[] { 0 }, 200);
        last.SetResult(published - 1);
        await Wait.ForAsync(readingAll, "the reading subscriber's messages", Long);

        // The publisher's connection still works; the reader got everything, in order.
        Assert.Empty(await publisher.CaughtUpAsync());
        Assert.Equal(Enumerable.Range(0, published), read);
        IReadOnlyList<RosBridgeConnectionStatistics> stats = bridge.GetConnectionStatistics();
        Assert.Equal(0, stats[1].DroppedMessages);
        long dropped = stats[0].DroppedMessages;
        Assert.True(dropped >= 200);

        // The stalled one lost messages by the old rules, counted and told.
        (List<int> received, long told) = await ReadAllAsync(stalled, published, dropped);
        Assert.Equal(published, received.Count + dropped);
        Assert.Equal(received.OrderBy(n => n), received);
        Assert.Equal(dropped, told);
    }

    [Fact]
    public async Task Service_replies_and_action_results_reach_a_client_whose_topic_queue_is_full_and_so_does_its_newest_feedback()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxSendQueueBytes = 16 * 1024 });
        string topic = Names.Unique("/flood");
        string service = Names.Unique("/add_two_ints");
        string action = Names.Unique("/fibonacci");
        string ros1Result = Names.Unique("/ros1_fibonacci") + "/result";
        await using RawClient stalled = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient peer = await RawClient.ConnectAsync(bridge.Uri);
        await peer.SendAsync(new { op = "advertise", topic, type = "std_msgs/String" });
        await peer.SendAsync(new { op = "advertise", topic = ros1Result, type = "actionlib_tutorials/FibonacciActionResult" });
        await peer.SendAsync(new { op = "advertise_service", service, type = "rospy_tutorials/AddTwoInts" });
        await peer.SendAsync(new { op = "advertise_action", action, type = FibonacciType });
        Assert.Empty(await peer.CaughtUpAsync());
        await stalled.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        await stalled.SendAsync(new { op = "subscribe", topic = ros1Result });
        await stalled.SendAsync(new { op = "call_service", id = "call", service, args = new { a = 2, b = 3 } });
        await stalled.SendAsync(new { op = "send_action_goal", id = "goal", action, action_type = FibonacciType, args = new { order = 3 }, feedback = true });
        await stalled.CaughtUpAsync();
        var asked = new[] { await peer.ReceiveAsync(), await peer.ReceiveAsync() };
        JsonElement call = asked.Single(m => m.Str("op") == "call_service");
        JsonElement goal = asked.Single(m => m.Str("op") == "send_action_goal");

        int published = await FloodUntilDroppingAsync(bridge, peer, topic, 0, new[] { 0 }, 1);
        await peer.SendAsync(new { op = "service_response", id = call.Str("id"), service, values = new { sum = 5 }, result = true });
        for (int n = 0; n < 30; n++)
        {
            await peer.SendAsync(new { op = "action_feedback", id = goal.Str("id"), action, values = new { partial_sequence = new[] { n } } });
        }

        await peer.SendAsync(new { op = "action_result", id = goal.Str("id"), action, values = new { sequence = new[] { 0, 1, 1, 2 } }, status = 4, result = true });
        await peer.SendAsync(new { op = "publish", topic = ros1Result, msg = new { status = new { status = 3 } } });
        await FloodUntilDroppingAsync(bridge, peer, topic, published, new[] { 0 }, bridge.GetConnectionStatistics()[0].DroppedMessages + 200);
        Assert.Empty(await peer.CaughtUpAsync());

        List<JsonElement> received = await stalled.CaughtUpAsync();

        Assert.True(bridge.GetConnectionStatistics()[0].DroppedMessages > 200);
        JsonElement reply = Assert.Single(received, m => m.Str("op") == "service_response");
        Assert.Equal("call", reply.Str("id"));
        Assert.Equal(5, reply.GetProperty("values").GetProperty("sum").GetInt32());
        JsonElement result = Assert.Single(received, m => m.Str("op") == "action_result");
        Assert.Equal("goal", result.Str("id"));
        Assert.Single(received, m => m.Str("op") == "publish" && m.Str("topic") == ros1Result);
        // The newest 10 feedback messages always arrive (exactly those when the queue stayed backed up throughout).
        List<int> feedback = received.Where(m => m.Str("op") == "action_feedback").Select(m => m.GetProperty("values").GetProperty("partial_sequence")[0].GetInt32()).ToList();
        Assert.Equal(Enumerable.Range(20, 10), feedback.TakeLast(10));
        Assert.Equal(feedback.OrderBy(n => n), feedback);
    }

    // Publishes numbered messages from `from` on until each connection of `stalled` has dropped at
    // least `until` and its writer is stuck (the kernel's buffers for it are full: tens of MiB on
    // loopback); returns the next number.
    private static async Task<int> FloodUntilDroppingAsync(RosBridgeServer bridge, RawClient publisher, string topic, int from, int[] stalled, long until)
    {
        const int Batch = 100;
        const int Most = 100_000;
        // 30 batches of 100 messages of 4 KB, some 12 MB, with not one more message sent: a
        // writer merely starved of CPU on a loaded machine would have moved by then.
        const int StuckBatches = 30;
        int n = from;
        long lastSent = -1;
        int stuck = 0;
        while (true)
        {
            IReadOnlyList<RosBridgeConnectionStatistics> all = bridge.GetConnectionStatistics();
            RosBridgeConnectionStatistics[] stats = stalled.Select(i => all[i]).ToArray();
            long sent = stats.Sum(s => s.SentMessages);
            stuck = sent == lastSent ? stuck + 1 : 0;
            lastSent = sent;
            if (stats.All(s => s.DroppedMessages >= until) && stuck >= StuckBatches)
            {
                break;
            }

            Assert.True(n - from < Most, $"{Most} messages to a client that does not read, and it dropped fewer than {until}.");
            for (int end = n + Batch; n < end; n++)
            {
                await publisher.SendAsync(new { op = "publish", topic, msg = new { data = $"{n}:{Payload}" } });
            }
        }

        return n;
    }

    // Reads until the last published message has come and the status warnings have told `dropped`; returns the numbers received and the count told.
    private static async Task<(List<int> Received, long Told)> ReadAllAsync(RawClient client, int published, long dropped)
    {
        var received = new List<int>();
        long told = 0;
        while (received.LastOrDefault(-1) != published - 1 || told < dropped)
        {
            JsonElement message = await client.ReceiveAsync(Long);
            if (message.Str("op") == "publish")
            {
                string data = message.GetProperty("msg").Str("data")!;
                received.Add(int.Parse(data[..data.IndexOf(':')]));
            }
            else if (message.Str("op") == "status" && message.Str("level") == "warning")
            {
                Match count = Regex.Match(message.Str("msg")!, "^Dropped ([0-9]+) ");
                Assert.True(count.Success, message.GetRawText());
                told += long.Parse(count.Groups[1].Value);
            }
        }

        // Anything more (a late report) would show here, before the probe's answer.
        foreach (JsonElement late in await client.CaughtUpAsync())
        {
            if (late.Str("op") == "status")
            {
                told += long.Parse(Regex.Match(late.Str("msg")!, "^Dropped ([0-9]+) ").Groups[1].Value);
            }
        }

        return (received, told);
    }

    // How many numbers at the end follow one another without a gap.
    private static int TrailingRun(List<int> numbers)
    {
        int run = numbers.Count == 0 ? 0 : 1;
        for (int i = numbers.Count - 1; i > 0 && numbers[i - 1] == numbers[i] - 1; i--)
        {
            run++;
        }

        return run;
    }
}

namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Net.WebSockets;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

[Collection(HeavyLoadCollection.Name)]
[TestKind(Kind.Integration)]
public class ConnectionLimitTests
{
    [Fact]
    public async Task A_subscriber_that_never_reads_loses_its_oldest_messages_while_memory_stays_bounded_and_another_subscriber_gets_all_in_order()
    {
        const int Total = 100_000;
        const int Batch = 500;
        const long QueueBytes = 256 * 1024;
        const long HeapBound = 8L * 1024 * 1024;
        string payload = new('p', 200);
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxSendQueueBytes = QueueBytes });
        string topic = Names.Unique("/flood");

        // Never calls ReceiveAsync: the kernel's buffers fill, then the bridge's queue for it.
        await using RawClient stalled = await RawClient.ConnectAsync(bridge.Uri);
        await stalled.SendAsync(new { op = "subscribe", topic, type = "std_msgs/String" });
        await using RosSocket reader = await BridgeClient.ConnectAsync(bridge.Uri);
        var received = new Inbox<string>();
        reader.Subscribe<Std.String>(topic, m => received.Add(m.data));
        await reader.CaughtUpAsync();
        await using RosSocket publisher = await BridgeClient.ConnectAsync(bridge.Uri);
        string publication = publisher.Advertise<Std.String>(topic);
        await publisher.CaughtUpAsync();
        long heapBefore = GC.GetTotalMemory(forceFullCollection: true);

        // Checked as they come and not kept, so the test's own memory does not cloud the heap figure.
        int inOrder = 0;
        for (int sent = 0; sent < Total; sent += Batch)
        {
            for (int n = sent; n < sent + Batch; n++)
            {
                publisher.Publish(publication, new Std.String { data = $"{n}:{payload}" });
            }

            // The healthy subscriber keeps up in batches, so only the stalled one can fall behind.
            foreach (string message in await received.TakeAsync(Batch, TimeSpan.FromSeconds(30)))
            {
                if (message == $"{inOrder}:{payload}")
                {
                    inOrder++;
                }
            }
        }

        long heapGrowth = GC.GetTotalMemory(forceFullCollection: true) - heapBefore;
        RosBridgeConnectionStatistics slow = bridge.GetConnectionStatistics().OrderByDescending(c => c.DroppedMessages).First();

        Assert.Equal(Total, inOrder);
        Assert.True(slow.DroppedMessages > 0, "The stalled subscriber dropped nothing.");
        Assert.True(slow.QueuedBytes <= QueueBytes, $"The stalled subscriber's queue holds {slow.QueuedBytes} bytes, over the bound of {QueueBytes}.");
        Assert.True(heapGrowth < HeapBound, $"The heap grew by {heapGrowth / 1024} KiB while a subscriber stalled; the bound is {HeapBound / 1024} KiB (unbounded, the 100,000 messages would take over 20 MiB).");
        Assert.Equal(1, bridge.GetConnectionStatistics().Count(c => c.DroppedMessages > 0));
    }

    [Fact]
    public async Task The_client_past_MaxClients_is_closed_with_a_reason_and_a_log_line_while_the_others_keep_working()
    {
        var log = new RecordingLoggerProvider();
        using ILoggerFactory loggers = LoggerFactory.Create(logging => logging.AddProvider(log));
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxClients = 2, LoggerFactory = loggers });
        await using RawClient first = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient second = await RawClient.ConnectAsync(bridge.Uri);
        Assert.Empty(await first.CaughtUpAsync());
        Assert.Empty(await second.CaughtUpAsync());

        await using RawClient third = await RawClient.ConnectAsync(bridge.Uri);
        (WebSocketCloseStatus? status, string? reason, List<System.Text.Json.JsonElement> before) = await third.ClosedAsync();

        Assert.Equal((WebSocketCloseStatus)1013, status);
        Assert.Contains("at most 2 clients", reason);
        Assert.Empty(before);
        Assert.Contains(log.Warnings, line => line.Contains("maximum of 2 clients"));
        Assert.Empty(await first.CaughtUpAsync());
        Assert.Equal(2, bridge.ConnectionCount);
    }

    [Fact]
    public async Task A_place_freed_by_a_leaving_client_is_given_to_the_next()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, MaxClients = 1 });
        await using (RawClient first = await RawClient.ConnectAsync(bridge.Uri))
        {
            Assert.Empty(await first.CaughtUpAsync());
        }

        await Wait.UntilAsync(() => bridge.ConnectionCount == 0, "the first client is gone");
        await using RawClient next = await RawClient.ConnectAsync(bridge.Uri);

        Assert.Empty(await next.CaughtUpAsync());
    }
}

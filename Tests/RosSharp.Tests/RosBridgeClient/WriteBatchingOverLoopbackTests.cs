namespace RosSharp.Tests.RosBridgeClient;

using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// Write batching on a real connection: publishes queued before the socket opens share a few
/// socket writes, and a message alone still goes out at once.
/// </summary>
[TestKind(Kind.Integration)]
public class WriteBatchingOverLoopbackTests : LoopbackSocketTest
{
    public WriteBatchingOverLoopbackTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Fact]
    public async Task Publishes_queued_before_the_connection_opens_go_out_in_a_few_socket_writes_all_in_order()
    {
        const int Count = 500;
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        var protocol = new WebSocketNetProtocol(bridge.Uri);
        await using var socket = new RosSocket(protocol, TestTransports.Options("microsoft", Output));
        string publication = socket.Advertise<Std.String>(UniqueName.For("/batched"));
        for (int i = 0; i < Count; i++)
        {
            socket.Publish(publication, new Std.String { data = i.ToString("D4", System.Globalization.CultureInfo.InvariantCulture) });
        }

        await socket.ConnectAsync().WaitAsync(Bound);
        await Poll.UntilAsync(() => bridge.CountOf("publish") == Count, $"all {Count} publishes to arrive", Bound);

        Assert.Equal(
            Enumerable.Range(0, Count).Select(i => i.ToString("D4", System.Globalization.CultureInfo.InvariantCulture)),
            bridge.ReceivedOps("publish").Select(p => p.GetProperty("msg").GetProperty("data").GetString()));
        // About 40 KiB of frames: the upgrade request and a handful of writes, not one per message.
        Output.WriteLine($"{protocol.ConnectionWrites} socket writes for {Count + 1} messages");
        Assert.InRange(protocol.ConnectionWrites, 1, 20);

        // Alone, a message still goes out at once: nothing waits for company that is not coming.
        socket.Publish(publication, new Std.String { data = "last" });
        await Poll.UntilAsync(() => bridge.CountOf("publish") == Count + 1, "the last publish to arrive", Bound);
    }

}

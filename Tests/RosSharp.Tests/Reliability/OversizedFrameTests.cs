namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Text;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Bridge;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// A hostile server sends one message far over <see cref="RosSocketOptions.MaxMessageSize"/>:
/// the handler never sees it, the log names its size, the connection goes on, and on
/// ClientWebSocket the message is never held in memory. Alone in its collection, because it
/// measures the process's allocations.
/// </summary>
[Collection(HeavyLoadCollection.Name)]
[TestKind(Kind.Integration)]
public class OversizedFrameTests : LoopbackSocketTest
{
    private const long Limit = 1024 * 1024;
    private const int Chunk = 64 * 1024;

    public OversizedFrameTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [InlineData("net", 1024)] // 64 MiB
    [InlineData("sharp", 64)] // 4 MiB: websocket-sharp holds the message whole before it is refused.
    [InlineData("user", 64)] // 4 MiB: RosSocket refuses what a user's transport read whole, before parsing it.
    public async Task A_message_over_the_limit_is_skipped_while_read_with_a_line_naming_its_size_and_the_next_one_arrives(string transport, int chunks)
    {
        var lines = new ConcurrentQueue<string>();
        await using LoopbackSession session = await StartAsync(transport, "microsoft", o => o with { Log = RecordTo(lines), MaxMessageSize = Limit });
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/oversized");
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<Std.String>(topic, m => received.Enqueue(m.data));
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 1, "the subscription to reach the bridge");
        LoopbackConnection connection = await bridge.WaitForConnectionAsync();
        byte[] head = Encoding.UTF8.GetBytes("{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":{\"data\":\"");
        byte[] chunk = head.Concat(Enumerable.Repeat((byte)'x', Chunk - head.Length)).ToArray();
        long size = (long)Chunk * chunks;

        long allocatedBefore = GC.GetTotalAllocatedBytes(precise: true);
        await connection.SendRepeatedAsync(chunk, chunks).WaitAsync(Bound);
        await connection.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "after" } })).WaitAsync(Bound);
        await Poll.UntilAsync(() => !received.IsEmpty, "the message after the oversized one", Bound);
        long allocated = GC.GetTotalAllocatedBytes(precise: true) - allocatedBefore;

        Assert.Equal(new[] { "after" }, received);
        Assert.Equal(RosSocketState.Connected, socket.State);
        Assert.Contains(lines, line => line.Contains($"Skipped a message of {size} bytes", StringComparison.Ordinal) && line.Contains(Limit.ToString(), StringComparison.Ordinal));
        if (transport == "net")
        {
            // Assembled, the message alone would be 64 MiB (and its string twice that); skipped
            // while read, the whole exchange allocates a few MB of buffers.
            Assert.True(allocated < size / 4, $"receiving a {size}-byte message allocated {allocated} bytes");
        }
    }
}

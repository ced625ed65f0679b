namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Text;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// A text message from the server that is not UTF-8: where the transport lets it through it is
/// skipped like malformed JSON; where the WebSocket layer itself ends the connection (RFC 6455
/// §8.1), the reason says so instead of passing for an ordinary close.
/// </summary>
[TestKind(Kind.Integration)]
public class InvalidUtf8FrameTests : LoopbackSocketTest
{
    public InvalidUtf8FrameTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task On_websocket_sharp_the_message_is_skipped_with_a_line_that_names_it_and_the_connection_goes_on(string serializer)
    {
        var lines = new ConcurrentQueue<string>();
        await using LoopbackSession session = await StartAsync("sharp", serializer, o => o with { Log = RecordTo(lines) });
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/utf8");
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<Std.String>(topic, m => received.Enqueue(m.data));
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 1, "the subscription to reach the bridge");
        LoopbackConnection connection = await bridge.WaitForConnectionAsync();

        await connection.SendTextBytesAsync(BadPublish(topic)).WaitAsync(Bound);
        await connection.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "after" } })).WaitAsync(Bound);
        await Poll.UntilAsync(() => !received.IsEmpty, "the message after the bad one", Bound);

        Assert.Equal(new[] { "after" }, received);
        Assert.Equal(RosSocketState.Connected, socket.State);
        Assert.Contains(lines, line => line.Contains("Skipped a message from the bridge: The message is not valid UTF-8.", StringComparison.Ordinal));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task On_ClientWebSocket_the_lost_connection_names_invalid_utf8_not_a_close_by_the_server(string serializer)
    {
        var lines = new ConcurrentQueue<string>();
        await using LoopbackSession session = await StartAsync("net", serializer, o => o with { Log = RecordTo(lines) });
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/utf8");
        LoopbackConnection connection = await bridge.WaitForConnectionAsync();

        await connection.SendTextBytesAsync(BadPublish(topic)).WaitAsync(Bound);
        await socket.Completion.WaitAsync(Bound);

        RosConnectionException reason = Assert.IsType<RosConnectionException>(socket.CloseReason);
        Assert.Contains("not valid UTF-8", reason.Message, StringComparison.Ordinal);
        Assert.Contains(lines, line => line.Contains("not valid UTF-8", StringComparison.Ordinal));
        Assert.DoesNotContain(lines, line => line.Contains("closed by the server", StringComparison.Ordinal));
    }

    /// <summary>A publish on <paramref name="topic"/> whose string holds 0xC3 0x28, a lead byte without its continuation; <see cref="InvalidUtf8ParseTests"/> parses it too.</summary>
    internal static byte[] BadPublish(string topic)
    {
        byte[] head = Encoding.UTF8.GetBytes("{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":{\"data\":\"");
        return head.Concat(new byte[] { 0xC3, 0x28 }).Concat(Encoding.UTF8.GetBytes("\"}}")).ToArray();
    }
}

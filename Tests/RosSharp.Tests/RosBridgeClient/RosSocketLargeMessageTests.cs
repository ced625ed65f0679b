namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Text;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using M = RosSharp.RosBridgeClient.MessageTypes;

/// <summary>A message far larger than one WebSocket frame, on both transports and with both serializers.</summary>
/// <remarks>A class of its own so that xUnit runs it beside the other socket tests.</remarks>
[TestKind(Kind.Integration)]
public class RosSocketLargeMessageTests : LoopbackSocketTest
{
    // Generous: these tests move megabytes, and a shared two-core machine can be slow; a pass takes a few seconds.
    private static readonly TimeSpan Generous = TimeSpan.FromSeconds(30);
    public RosSocketLargeMessageTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_5_MB_message_arrives_whole_in_both_directions(string transport, string serializer)
    {
        // Whole, not as fragments (RealBridgeFragmentTests covers those): the point is one 5 MB frame each way.
        await using LoopbackSession session = await StartAsync(transport, serializer, options => options with { FragmentSize = null });
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/big");
        string big = LargeText(5 * 1024 * 1024);
        var received = new TaskCompletionSource<string>(TaskCreationOptions.RunContinuationsAsynchronously);
        string advertisement = socket.Advertise<M.Std.String>(topic);
        socket.Subscribe<M.Std.String>(topic, message => received.TrySetResult(message.data));

        await socket.PublishAsync(advertisement, new M.Std.String { data = big }).AsTask().WaitAsync(Generous);
        JsonElement publish = await bridge.WaitForOpAsync("publish", m => m.GetProperty("topic").GetString() == topic, Generous);
        await bridge.WaitForOpAsync("subscribe");
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = big } })).WaitAsync(Generous);

        Assert.Equal(big, publish.GetProperty("msg").GetProperty("data").GetString());
        Assert.Equal(big, await received.Task.WaitAsync(Generous));
        Assert.Equal(0, bridge.BinaryMessages);
        Assert.Empty(bridge.Errors);
    }

    /// <summary>Text of about <paramref name="chars"/> characters that is not one repeated block, with non-ASCII characters and escapes.</summary>
    private static string LargeText(int chars)
    {
        const string Line = " héllo wörld ✓ 日本語, a line long enough that the text is mostly plain runs; \"q\" \\\n";
        var text = new StringBuilder(chars + Line.Length + 16);
        for (int i = 0; text.Length < chars; i++)
        {
            text.Append(i).Append(Line);
        }

        return text.ToString();
    }
}

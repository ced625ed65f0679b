namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// No null where the type has none: a message whose string is <c>null</c> (rosbridge refuses it
/// with an error and delivers nothing) reaches no handler; it is warned once however often it
/// comes, and the next good message is delivered.
/// </summary>
[TestKind(Kind.Integration)]
public class NullFieldRefusalTests : LoopbackSocketTest
{
    public NullFieldRefusalTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task A_message_with_a_null_string_is_refused_and_warned_once_and_the_next_good_one_is_delivered(string serializer)
    {
        var lines = new ConcurrentQueue<string>();
        await using LoopbackSession session = await StartAsync("net", serializer, o => o with { Log = RecordTo(lines) });
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/null_string");
        var received = new ConcurrentQueue<Std.String>();
        string id = socket.Subscribe<Std.String>(topic, received.Enqueue);
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 1, "the subscription to reach the bridge");

        for (int i = 0; i < 3; i++)
        {
            await bridge.SendAsync("{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":{\"data\":null}}");
        }

        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "good" } }));
        await Poll.UntilAsync(() => !received.IsEmpty, "the good message after the null ones", Bound);

        Assert.Equal(new[] { "good" }, received.Select(m => m.data));
        string line = Assert.Single(lines, l => l.Contains("null where a string is due", StringComparison.Ordinal));
        Assert.Contains(id, line, StringComparison.Ordinal);
        Assert.Contains(topic, line, StringComparison.Ordinal);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task A_service_response_with_a_null_string_fails_the_call_instead_of_answering_a_null(string serializer)
    {
        await using LoopbackSession session = await StartAsync("net", serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        Task<Std.String> call = socket.CallServiceAsync<Std.String, Std.String>("/echo", new Std.String { data = "x" });
        await Poll.UntilAsync(() => bridge.CountOf("call_service") == 1, "the call to reach the bridge");
        string callId = bridge.ReceivedOps("call_service").Single().GetProperty("id").GetString()!;

        await bridge.SendAsync("{\"op\":\"service_response\",\"service\":\"/echo\",\"id\":\"" + callId + "\",\"result\":true,\"values\":{\"data\":null}}");

        await Assert.ThrowsAsync<RosSerializationException>(() => call.WaitAsync(Bound));
    }
}

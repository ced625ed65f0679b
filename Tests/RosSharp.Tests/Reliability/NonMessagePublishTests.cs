namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// A handler gets only messages: a <c>publish</c> whose <c>msg</c> is missing, <c>null</c>, not
/// an object or not of the subscribed type reaches no handler, and the log names the
/// subscription, the topic and why — not "a handler threw".
/// </summary>
[TestKind(Kind.Integration)]
public class NonMessagePublishTests : LoopbackSocketTest
{
    public NonMessagePublishTests(ITestOutputHelper output)
        : base(output)
    {
    }

    public static TheoryData<string, string, string> Cases
    {
        get
        {
            var cases = new TheoryData<string, string, string>();
            var frames = new (string Msg, string Why)[]
            {
                ("", "without a 'msg'"),
                (",\"msg\":null", "its 'msg' is JSON Null, not an object"),
                (",\"msg\":\"text\"", "its 'msg' is JSON String, not an object"),
                (",\"msg\":[1]", "its 'msg' is JSON Array, not an object"),
                (",\"msg\":5", "its 'msg' is JSON Number, not an object"),
                (",\"msg\":{\"data\":5}", "The JSON does not fit String"),
                (",\"msg\":{\"data\":[1,2]}", "The JSON does not fit String"),
                (",\"msg\":{\"data\":{\"deep\":true}}", "The JSON does not fit String"),
            };
            foreach (string serializer in new[] { "microsoft", "newtonsoft" })
            {
                foreach ((string msg, string why) in frames)
                {
                    cases.Add(serializer, msg, why);
                }
            }

            return cases;
        }
    }

    [Theory]
    [MemberData(nameof(Cases))]
    public async Task A_publish_that_is_no_message_of_the_type_reaches_no_handler_and_the_log_says_which_subscription_and_why(string serializer, string msgField, string why)
    {
        var lines = new ConcurrentQueue<string>();
        await using LoopbackSession session = await StartAsync("net", serializer, o => o with { Log = RecordTo(lines) });
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/not_a_message");
        string other = UniqueName.For("/bystander");
        var received = new ConcurrentQueue<Std.String?>();
        var onOther = new ConcurrentQueue<string>();
        string id = socket.Subscribe<Std.String>(topic, received.Enqueue);
        socket.Subscribe<Std.String>(other, m => onOther.Enqueue(m.data));
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 2, "both subscriptions to reach the bridge");

        await bridge.SendAsync("{\"op\":\"publish\",\"topic\":\"" + topic + "\"" + msgField + "}");
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic = other, msg = new { data = "unaffected" } }));
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "later" } }));
        await Poll.UntilAsync(() => !received.IsEmpty && !onOther.IsEmpty, "the valid messages after the bad one", Bound);

        Assert.Equal(new[] { "later" }, received.Select(m => m!.data));
        Assert.Equal(new[] { "unaffected" }, onOther);
        string line = Assert.Single(lines, l => l.Contains(why, StringComparison.Ordinal));
        Assert.Contains(id, line, StringComparison.Ordinal);
        Assert.Contains(topic, line, StringComparison.Ordinal);
        Assert.DoesNotContain(lines, l => l.Contains("threw", StringComparison.Ordinal));
        Assert.Equal(RosSocketState.Connected, socket.State);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task An_empty_msg_is_a_message_of_defaults_and_is_delivered(string serializer)
    {
        var lines = new ConcurrentQueue<string>();
        await using LoopbackSession session = await StartAsync("net", serializer, o => o with { Log = RecordTo(lines) });
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/defaults");
        var received = new ConcurrentQueue<Std.String?>();
        socket.Subscribe<Std.String>(topic, received.Enqueue);
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 1, "the subscription to reach the bridge");

        await bridge.SendAsync("{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":{}}");
        await Poll.UntilAsync(() => !received.IsEmpty, "the message of defaults", Bound);

        Std.String? message = Assert.Single(received);
        Assert.NotNull(message);
        Assert.Equal("", message!.data);
        Assert.DoesNotContain(lines, l => l.Contains("Skipped", StringComparison.Ordinal));
    }
}

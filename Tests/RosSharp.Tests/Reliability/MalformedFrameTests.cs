namespace RosSharp.Tests.Reliability;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// Property-style: a seeded generator of broken input from the bridge, of many kinds, against a
/// client whose subscriptions must all keep working on the same connection.
/// </summary>
[TestKind(Kind.Integration)]
public class MalformedFrameTests : LoopbackSocketTest
{
    private const int Seed = 20261213;
    private const int Frames = 1000;
    private const int ValidEvery = 50;

    public MalformedFrameTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Fact]
    public async Task A_thousand_malformed_frames_of_many_kinds_are_skipped_and_every_subscription_keeps_working()
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        // The sockets' log lines would be a thousand warnings; only the outcome matters here.
        await using RosSocket socket = await TestTransports.ConnectAsync("net", "microsoft", bridge.Uri, null);
        string target = UniqueName.For("/target");
        string other = UniqueName.For("/other");
        var onTarget = new ConcurrentQueue<string>();
        var onOther = new ConcurrentQueue<string>();
        socket.Subscribe<Std.String>(target, m => onTarget.Enqueue(m.data));
        socket.Subscribe<Std.String>(other, m => onOther.Enqueue(m.data));
        await Poll.UntilAsync(() => bridge.CountOf("subscribe") == 2, "both subscriptions to reach the bridge");
        LoopbackConnection connection = await bridge.WaitForConnectionAsync();
        var generator = new MalformedFrames(new Random(Seed), target);

        var sends = new List<Task>();
        var kinds = new HashSet<string>();
        int valid = 0;
        for (int n = 1; n <= Frames; n++)
        {
            (string kind, string frame) = generator.Next();
            kinds.Add(kind);
            sends.Add(connection.SendAsync(frame));
            if (n % ValidEvery == 0)
            {
                sends.Add(connection.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic = other, msg = new { data = "valid " + (++valid) } })));
            }
        }

        sends.Add(connection.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic = target, msg = new { data = "after the storm" } })));
        await Task.WhenAll(sends).WaitAsync(Bound);

        await Poll.UntilAsync(() => onTarget.Contains("after the storm") && onOther.Count == valid, "the valid messages to be delivered", Bound);
        Assert.Equal(Enumerable.Range(1, valid).Select(i => "valid " + i), onOther);
        Assert.True(kinds.Count >= 20, $"only {kinds.Count} kinds of malformed input were generated");
        Assert.Equal(RosSocketState.Connected, socket.State);
        Assert.Single(bridge.Connections);
        Assert.False(connection.Ended.IsCompleted);
        // The connection also still carries traffic the other way.
        string publication = socket.Advertise<Std.String>(target);
        await socket.PublishAsync(publication, new Std.String { data = "outbound" }).AsTask().WaitAsync(Bound);
        await bridge.WaitForOpAsync("publish", m => m.GetProperty("msg").GetProperty("data").GetString() == "outbound");
    }

    /// <summary>Broken frames a faulty or hostile bridge might send, chosen by a seeded random source.</summary>
    private sealed class MalformedFrames
    {
        private readonly Random random;
        private readonly string subscribedTopic;
        private readonly Func<string>[] kinds;
        private readonly string[] names;
        private int series;

        public MalformedFrames(Random random, string subscribedTopic)
        {
            this.random = random;
            this.subscribedTopic = subscribedTopic;
            var table = new (string Name, Func<string> Make)[]
            {
                ("garbage text", () => Garbage(1 + random.Next(200))),
                ("truncated JSON", () => Truncated(Json(new { op = "publish", topic = subscribedTopic, msg = new { data = "cut" } }))),
                ("whitespace only", () => Pick(" ", "\n", "\t \r\n")),
                ("JSON array", () => "[1,2,{\"op\":\"publish\"}]"),
                ("JSON scalar", () => Pick("42", "\"publish\"", "null", "true", "-1e400")),
                ("no op", () => Json(new { topic = subscribedTopic, msg = new { data = "x" } })),
                ("op not a string", () => "{\"op\":" + Pick("7", "[\"publish\"]", "{\"a\":1}", "null", "false") + ",\"topic\":\"" + subscribedTopic + "\"}"),
                ("unknown op", () => Json(new { op = "op_" + random.Next(), id = "x" })),
                ("publish without topic", () => Json(new { op = "publish", msg = new { data = "x" } })),
                ("publish with a numeric topic", () => "{\"op\":\"publish\",\"topic\":12,\"msg\":{\"data\":\"x\"}}"),
                ("publish without msg", () => Json(new { op = "publish", topic = subscribedTopic })),
                ("publish with a mistyped msg", () => "{\"op\":\"publish\",\"topic\":\"" + subscribedTopic + "\",\"msg\":" + Pick("{\"data\":5}", "{\"data\":[1,2]}", "\"text\"", "[1]", "{\"data\":{\"deep\":true}}") + "}"),
                ("publish on an unknown topic", () => Json(new { op = "publish", topic = "/nobody/" + random.Next(), msg = new { data = "x" } })),
                ("service_response for an unknown call", () => Json(new { op = "service_response", id = "call_service:/x:" + random.Next(), service = "/x", values = new { }, result = true })),
                ("service_response with a mistyped id", () => "{\"op\":\"service_response\",\"id\":" + random.Next() + ",\"result\":\"yes\"}"),
                ("call_service for an unoffered service", () => Json(new { op = "call_service", id = "service_request:/x:1", service = "/unoffered", args = new { } })),
                ("action_feedback for an unknown goal", () => Json(new { op = "action_feedback", id = "goal:" + random.Next(), action = "/a", values = new { } })),
                ("action_result for an unknown goal", () => Json(new { op = "action_result", id = "goal:" + random.Next(), action = "/a", values = "error", status = "six", result = 1 })),
                ("send_action_goal for an unadvertised action", () => Json(new { op = "send_action_goal", id = "action_goal:/a:1", action = "/unadvertised", action_type = "x/action/Y", args = new { } })),
                ("cancel_action_goal for an unadvertised action", () => Json(new { op = "cancel_action_goal", id = "action_goal:/a:1", action = "/unadvertised" })),
                ("status with mistyped fields", () => "{\"op\":\"status\",\"level\":" + Pick("3", "null", "\"loud\"", "[]") + ",\"msg\":" + Pick("{}", "1", "\"text\"") + "}"),
                ("fragment missing fields", () => "{\"op\":\"fragment\",\"id\":\"f" + random.Next() + "\"" + Pick(",\"data\":\"x\"", ",\"num\":0", ",\"total\":2", "") + "}"),
                ("fragment with num out of range", () => Json(new { op = "fragment", id = "f" + random.Next(), data = "{", num = Pick(5, -1, int.MaxValue), total = 2 })),
                ("fragment with an absurd total", () => Json(new { op = "fragment", id = "f" + random.Next(), data = "{", num = 0, total = Pick(0, -3, int.MaxValue) })),
                ("fragment series whose total changes", () => ChangingSeries()),
                ("fragment series of garbage", () => GarbageSeries()),
                ("fragment series left unfinished", () => Json(new { op = "fragment", id = "unfinished" + (series++), data = "{\"op\":", num = 0, total = 3 })),
                ("deeply nested JSON", () => new string('[', 5000) + new string(']', 5000)),
                ("deeply nested msg", () => "{\"op\":\"publish\",\"topic\":\"" + subscribedTopic + "\",\"msg\":" + new string('[', 3000) + new string(']', 3000) + "}"),
                ("lone surrogate escape", () => "{\"op\":\"publish\",\"topic\":\"" + subscribedTopic + "\",\"msg\":{\"data\":\"\\ud800\"}}"),
                ("lone surrogate escape in an envelope field", () => Pick("{\"op\":\"\\ud800\"}", "{\"op\":\"publish\",\"topic\":\"/t\\udd16\",\"msg\":{}}", "{\"op\":\"status\",\"level\":\"error\",\"msg\":\"\\ud83e\"}", "{\"op\":\"fragment\",\"id\":\"\\udd16\",\"data\":\"{\\ud83e\",\"num\":0,\"total\":2}")),
                ("duplicate keys", () => "{\"op\":\"publish\",\"op\":\"nonsense\",\"topic\":\"" + subscribedTopic + "\",\"msg\":{\"data\":\"dup\"}}"),
                ("unicode noise", () => "{\"op\":\"\u0000\u200b\uFFFF\",\"x\":\"" + Garbage(20) + "\"}"),
            };
            names = table.Select(k => k.Name).ToArray();
            kinds = table.Select(k => k.Make).ToArray();
        }

        public (string Kind, string Frame) Next()
        {
            int k = random.Next(kinds.Length);
            return (names[k], kinds[k]());
        }

        private static string Json(object value) => LoopbackBridge.ToJson(value);

        private T Pick<T>(params T[] choices) => choices[random.Next(choices.Length)];

        private string Garbage(int length)
        {
            var text = new StringBuilder(length);
            for (int i = 0; i < length; i++)
            {
                // Printable ASCII and a few characters JSON treats specially.
                text.Append(random.Next(10) == 0 ? Pick('{', '}', '"', '\\', ':', ',') : (char)random.Next(32, 127));
            }

            return text.ToString();
        }

        private string Truncated(string json) => json.Substring(0, random.Next(1, json.Length - 1));

        private string ChangingSeries()
        {
            string id = "changing" + (series++);
            // Only the first is sent as it is; the second would claim a different total. One frame
            // per call, so this kind sends the opening, and the next call of it a contradiction.
            return Json(new { op = "fragment", id = random.Next(2) == 0 ? id : "changing" + (series - 2), data = "{\"op\"", num = random.Next(2), total = 2 + random.Next(3) });
        }

        private string GarbageSeries()
        {
            // A complete one-piece series whose assembled text is not JSON.
            return Json(new { op = "fragment", id = "garbage" + (series++), data = Garbage(30), num = 0, total = 1 });
        }
    }
}

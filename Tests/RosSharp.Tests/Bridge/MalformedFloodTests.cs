namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using System.Text.Json;
using System.Threading.Tasks;
using Xunit;

// 1,000 malformed frames of many kinds, made by a generator with a fixed seed, at one client's
// connection: the bridge answers, crashes on none, hangs on none, and every connection — the
// sender's and a bystander's — still works afterwards.
[TestKind(Kind.Integration)]
public class MalformedFloodTests : IClassFixture<BridgeFixture>
{
    private const int Frames = 1_000;
    private static readonly string[] Ops =
    {
        "advertise", "unadvertise", "publish", "subscribe", "unsubscribe", "call_service", "advertise_service",
        "unadvertise_service", "service_response", "advertise_action", "unadvertise_action", "send_action_goal",
        "cancel_action_goal", "action_feedback", "action_result", "fragment", "status", "set_level", "auth", "teleport",
    };

    private static readonly string[] Fields =
    {
        "id", "topic", "type", "msg", "service", "args", "values", "result", "action", "action_type", "status",
        "feedback", "data", "num", "total", "level", "throttle_rate", "queue_length", "compression", "latch",
    };

    private readonly BridgeFixture bridge;

    public MalformedFloodTests(BridgeFixture bridge)
    {
        this.bridge = bridge;
    }

    [Fact]
    public async Task A_thousand_malformed_frames_of_many_kinds_leave_the_bridge_and_every_connection_working()
    {
        string topic = Names.Unique("/after_the_flood");
        await using RawClient bystander = await RawClient.ConnectAsync(bridge.Uri);
        await bystander.SendAsync(new { op = "subscribe", topic });
        await bystander.CaughtUpAsync();
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);
        var random = new Random(20261213);

        for (int i = 0; i < Frames; i++)
        {
            await sender.SendTextAsync(Malformed(random, i));
        }

        // The probe is answered only after every frame before it was handled: no hang, no crash.
        List<JsonElement> answers = await sender.CaughtUpAsync();
        Assert.NotEmpty(answers);
        Assert.All(answers, answer => Assert.Contains(answer.Str("op"), new[] { "status", "service_response", "action_result", "publish", "send_action_goal", "call_service", "cancel_action_goal", "action_feedback" }));
        Assert.Contains(answers, answer => answer.Str("op") == "status" && answer.Str("level") == "error");

        await sender.SendAsync(new { op = "publish", topic, msg = new { data = "still here" } });
        JsonElement delivered = await bystander.ExpectAsync("publish");
        Assert.Equal("still here", delivered.GetProperty("msg").Str("data"));
    }

    private static string Malformed(Random random, int index)
    {
        string op = Ops[random.Next(Ops.Length)];
        switch (random.Next(8))
        {
            case 0:
                // Not JSON, or cut short.
                string whole = JsonSerializer.Serialize(new { op, id = $"f{index}", topic = "/flood" });
                return whole.Substring(0, random.Next(whole.Length));
            case 1:
                // JSON, but not an object.
                return random.Next(3) switch { 0 => "[\"op\"]", 1 => random.Next().ToString(System.Globalization.CultureInfo.InvariantCulture), _ => "\"publish\"" };
            case 2:
                // No op, or an op of the wrong type.
                return random.Next(2) == 0 ? $"{{\"id\":\"f{index}\"}}" : $"{{\"op\":{random.Next()},\"id\":\"f{index}\"}}";
            case 3:
                // Random bytes as text.
                var junk = new StringBuilder();
                for (int j = random.Next(1, 64); j > 0; j--)
                {
                    junk.Append((char)random.Next(0x20, 0x7f));
                }

                return junk.ToString();
            default:
                // A known op with fields missing or of the wrong JSON type.
                var fields = new Dictionary<string, object?> { ["op"] = op, ["id"] = $"f{index}" };
                foreach (string field in Fields.OrderBy(_ => random.Next()).Take(random.Next(0, 5)))
                {
                    fields[field] = random.Next(6) switch
                    {
                        0 => random.Next(-5, 5),
                        1 => "/flood/" + random.Next(100),
                        2 => random.Next(2) == 0,
                        3 => new[] { 1, 2, 3 },
                        4 => null,
                        _ => new Dictionary<string, object> { ["data"] = random.Next() },
                    };
                }

                return JsonSerializer.Serialize(fields);
        }
    }
}

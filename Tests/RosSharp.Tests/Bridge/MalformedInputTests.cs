namespace RosSharp.Tests.Bridge;

using System.Collections.Generic;
using System.Net;
using System.Net.Http;
using System.Text.Json;
using System.Threading.Tasks;
using Xunit;

[TestKind(Kind.Integration)]
public class MalformedInputTests : IClassFixture<BridgeFixture>
{
    private readonly BridgeFixture bridge;

    public MalformedInputTests(BridgeFixture bridge)
    {
        this.bridge = bridge;
    }

    /// <summary>Raw text (with <c>{name}</c> standing for a unique name), words the status must contain, and the id it must carry.</summary>
    public static IEnumerable<object?[]> Cases() => new[]
    {
        new object?[] { "this is not json", "not valid JSON", null },
        new object?[] { "", "not valid JSON", null },
        new object?[] { "[1, 2, 3]", "not an object", null },
        new object?[] { "{\"id\":\"m1\"}", "no 'op'", "m1" },
        new object?[] { "{\"op\":42,\"id\":\"m2\"}", "'op'", "m2" },
        new object?[] { "{\"op\":\"teleport\",\"id\":\"m3\"}", "'teleport' is unknown", "m3" },
        new object?[] { "{\"op\":\"publish\",\"id\":\"m4\",\"msg\":{}}", "'topic' is missing", "m4" },
        new object?[] { "{\"op\":\"subscribe\",\"id\":\"m5\",\"topic\":5}", "'topic' is a number", "m5" },
        new object?[] { "{\"op\":\"publish\",\"id\":\"m6\",\"topic\":\"{name}\"}", "'msg' is missing", "m6" },
        new object?[] { "{\"op\":\"advertise\",\"id\":\"m7\",\"topic\":\"{name}\"}", "'type' is missing", "m7" },
        new object?[] { "{\"op\":\"service_response\",\"id\":\"m8\",\"service\":\"{name}\",\"result\":\"yes\"}", "'result' is a string", "m8" },
        new object?[] { "{\"op\":\"send_action_goal\",\"id\":\"m9\",\"action\":\"{name}\"}", "'action_type' is missing", "m9" },
        new object?[] { "{\"op\":\"action_result\",\"id\":\"m10\",\"action\":\"{name}\",\"status\":\"done\",\"result\":true}", "'status' is a string", "m10" },
        new object?[] { "{\"op\":\"set_level\",\"id\":\"m11\",\"level\":\"loud\"}", "'loud'", "m11" },
        new object?[] { "{\"op\":\"subscribe\",\"id\":\"m12\",\"topic\":\"{name}\",\"throttle_rate\":-5}", "'throttle_rate'", "m12" },
        new object?[] { "{\"op\":\"subscribe\",\"id\":\"m13\",\"topic\":\"{name}\",\"compression\":\"gzip\"}", "'gzip'", "m13" },
        new object?[] { "{\"op\":\"cancel_action_goal\",\"action\":\"{name}\"}", "'id' is missing", null },
        new object?[] { "{\"op\":\"publish\",\"id\":7,\"topic\":\"{name}\",\"msg\":{}}", "'id' is a number", null },
        new object?[] { "{\"op\":\"fragment\",\"id\":\"m14\",\"data\":\"x\",\"num\":5,\"total\":2}", "num 5", "m14" },
        new object?[] { "{\"op\":\"call_service\",\"id\":\"m15\"}", "'service' is missing", "m15" },
    };

    [Theory]
    [MemberData(nameof(Cases))]
    public async Task A_malformed_message_gets_a_status_error_and_the_connection_still_works(string raw, string expected, string? id)
    {
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);

        await client.SendTextAsync(raw.Replace("{name}", Names.Unique("/malformed")));
        List<JsonElement> answers = await client.CaughtUpAsync();

        JsonElement status = Assert.Single(answers);
        Assert.Equal("status", status.Str("op"));
        Assert.Equal("error", status.Str("level"));
        Assert.Contains(expected, status.Str("msg"));
        Assert.Equal(id, status.Str("id"));
    }

    [Fact]
    public async Task A_binary_frame_holding_json_is_read_like_text()
    {
        string topic = Names.Unique("/binary");
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "subscribe", topic });

        await client.SendBytesAsync(JsonSerializer.SerializeToUtf8Bytes(new { op = "publish", topic, msg = new { data = "bytes" } }), System.Net.WebSockets.WebSocketMessageType.Binary);

        Assert.Equal("bytes", (await client.ExpectAsync("publish")).GetProperty("msg").Str("data"));
    }

    [Fact]
    public async Task Set_level_none_silences_errors_and_set_level_error_brings_them_back()
    {
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "set_level", level = "none" });
        await client.SendTextAsync("not json");
        Assert.Empty(await client.CaughtUpAsync());

        await client.SendAsync(new { op = "set_level", level = "error" });
        await client.SendTextAsync("not json");

        Assert.Equal("error", Assert.Single(await client.CaughtUpAsync()).Str("level"));
    }

    [Fact]
    public async Task Warnings_are_sent_only_to_a_client_that_asked_for_them_with_set_level()
    {
        string topic = Names.Unique("/never_subscribed");
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);
        await client.SendAsync(new { op = "unsubscribe", topic });
        Assert.Empty(await client.CaughtUpAsync());

        await client.SendAsync(new { op = "set_level", level = "warning" });
        await client.SendAsync(new { op = "unsubscribe", id = "u1", topic });

        JsonElement warning = Assert.Single(await client.CaughtUpAsync());
        Assert.Equal("warning", warning.Str("level"));
        Assert.Equal("u1", warning.Str("id"));
        Assert.Contains(topic, warning.Str("msg"));
    }

    [Fact]
    public async Task Auth_is_accepted_without_a_reply_while_no_secret_is_configured()
    {
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);

        await client.SendAsync(new { op = "auth", mac = "m", client = "c", dest = "d", rand = "r", t = new { secs = 1, nsecs = 0 }, level = "user", end = new { secs = 2, nsecs = 0 } });

        Assert.Empty(await client.CaughtUpAsync());
    }

    [Fact]
    public async Task A_plain_http_request_is_answered_400_with_a_hint()
    {
        using var http = new HttpClient { Timeout = Wait.Default };
        var address = new System.UriBuilder(bridge.Uri) { Scheme = "http" }.Uri;

        using HttpResponseMessage response = await http.GetAsync(address);

        Assert.Equal(HttpStatusCode.BadRequest, response.StatusCode);
        Assert.Contains("WebSocket", await response.Content.ReadAsStringAsync());
    }
}

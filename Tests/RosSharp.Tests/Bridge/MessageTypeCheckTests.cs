namespace RosSharp.Tests.Bridge;

using System;
using System.Text;
using System.Text.Json;
using System.Threading.Tasks;
using Xunit;

/// <summary>
/// Messages of the types the bridge has definitions for are checked and completed as rosbridge's
/// message_conversion.py fills a ROS message from JSON: an unknown field or a value of the wrong
/// JSON type is refused with a status naming the field's path and is not relayed; missing fields
/// get their defaults. Types the bridge has no definition for pass untouched.
/// </summary>
[TestKind(Kind.Integration)]
public class MessageTypeCheckTests : IClassFixture<BridgeFixture>
{
    private readonly BridgeFixture bridge;

    public MessageTypeCheckTests(BridgeFixture bridge)
    {
        this.bridge = bridge;
    }

    [Fact]
    public async Task A_publish_with_an_unknown_field_is_refused_naming_it_and_the_next_good_one_arrives_first()
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, "geometry_msgs/Twist");

        await pair.Talker.SendAsync(new { op = "publish", topic = pair.Topic, msg = new { linear = new { x = 1, w = 2 } } });
        JsonElement status = await pair.Talker.ExpectAsync("status");
        await pair.Talker.SendAsync(new { op = "publish", topic = pair.Topic, msg = new { linear = new { x = 1.5 } } });
        JsonElement delivered = await pair.Listener.ExpectAsync("publish");

        Assert.Equal("error", status.Str("level"));
        Assert.Contains("geometry_msgs/Twist has no field 'linear.w'", status.Str("msg"));
        Assert.Contains(pair.Topic, status.Str("msg"));
        // The refused message never reached the subscriber: the first it hears is the good one, completed.
        Assert.Equal("""{"linear":{"x":1.5,"y":0,"z":0},"angular":{"x":0,"y":0,"z":0}}""", delivered.GetProperty("msg").GetRawText());
        Assert.Empty(await pair.Talker.CaughtUpAsync());
        Assert.Empty(await pair.Listener.CaughtUpAsync());
    }

    [Theory]
    [InlineData("geometry_msgs/Pose", """{"position":{"x":"one"}}""", "needs a number (float64) for field 'position.x', but got the string \"one\"")]
    [InlineData("geometry_msgs/Pose", """{"position":[1,2,3]}""", "needs a geometry_msgs/Point object for field 'position', but got a list of 3")]
    [InlineData("geometry_msgs/Polygon", """{"points":[{"x":1},{"z":true}]}""", "needs a number (float32) for field 'points[1].z', but got the boolean true")]
    [InlineData("geometry_msgs/Polygon", """{"points":{"x":1}}""", "needs a list (geometry_msgs/Point32[]) for field 'points', but got an object")]
    [InlineData("std_msgs/Int32", """{"data":1.5}""", "needs an integer from -2147483648 to 2147483647 (int32) for field 'data', but got the number 1.5")]
    [InlineData("std_msgs/Int32", """{"data":1.0}""", "(int32) for field 'data', but got the number 1.0")]
    [InlineData("std_msgs/Int64", """{"data":1e3}""", "(int64) for field 'data', but got the number 1e3")]
    [InlineData("std_msgs/Int16", """{"data":"7"}""", "(int16) for field 'data', but got the string \"7\"")]
    [InlineData("std_msgs/Int8", """{"data":200}""", "needs an integer from -128 to 127 (int8) for field 'data', but got the number 200")]
    [InlineData("std_msgs/UInt64", """{"data":-1}""", "(uint64) for field 'data', but got the number -1")]
    [InlineData("std_msgs/Float32", """{"data":1e39}""", "float32's range")]
    [InlineData("std_msgs/Bool", """{"data":1}""", "needs true or false (bool) for field 'data', but got the number 1")]
    [InlineData("std_msgs/String", """{"data":null}""", "needs a string (string) for field 'data', but got null")]
    [InlineData("std_msgs/Float64", """{"data":null}""", "needs a number (float64) for field 'data', but got null")]
    [InlineData("std_msgs/String", "\"text\"", "std_msgs/String is a message: it must be a JSON object, not the string \"text\"")]
    [InlineData("geometry_msgs/PoseWithCovariance", """{"covariance":[1,2,3]}""", "needs exactly 36 elements in field 'covariance' (float64[36]), but got 3")]
    [InlineData("sensor_msgs/Image", """{"data":"not base64!"}""", "needs base64 text or a list of uint8 (uint8[]) for field 'data', but got a string that is not base64")]
    [InlineData("sensor_msgs/Image", """{"data":[1,256]}""", "(uint8) for field 'data[1]', but got the number 256")]
    [InlineData("std_msgs/Header", """{"seq":-1}""", "(uint32) for field 'seq', but got the number -1")]
    [InlineData("std_msgs/Header", """{"stamp":{"secs":1.5}}""", "(uint32) for field 'stamp.secs', but got the number 1.5")]
    [InlineData("std_msgs/msg/Header", """{"stamp":{"sec":1,"seconds":2}}""", "std_msgs/msg/Header has no field 'stamp.seconds'")]
    [InlineData("shape_msgs/msg/SolidPrimitive", """{"dimensions":[1,2,3,4]}""", "allows at most 3 elements in field 'dimensions' (float64[<=3]), but got 4")]
    public async Task A_publish_of_the_wrong_json_type_is_refused_naming_the_fields_path(string type, string msg, string expected)
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, type);

        await pair.Talker.SendTextAsync($$"""{"op":"publish","topic":"{{pair.Topic}}","msg":{{msg}}}""");
        JsonElement status = await pair.Talker.ExpectAsync("status");

        Assert.Equal("error", status.Str("level"));
        Assert.Contains(expected, status.Str("msg"));
        Assert.StartsWith("publish: ", status.Str("msg"));
        Assert.Empty(await pair.Listener.CaughtUpAsync());
    }

    [Theory]
    // ROS 1 (short names): zeros everywhere, as genpy's constructors make them.
    [InlineData("geometry_msgs/Twist", "{}", """{"linear":{"x":0,"y":0,"z":0},"angular":{"x":0,"y":0,"z":0}}""")]
    [InlineData("geometry_msgs/Pose", """{"orientation":{"z":1}}""", """{"position":{"x":0,"y":0,"z":0},"orientation":{"x":0,"y":0,"z":1,"w":0}}""")]
    // ROS 2: the definition's default values (geometry_msgs/msg/Quaternion has w 1).
    [InlineData("geometry_msgs/msg/Pose", """{"position":{"x":2}}""", """{"position":{"x":2,"y":0,"z":0},"orientation":{"x":0,"y":0,"z":0,"w":1}}""")]
    [InlineData("std_msgs/msg/String", "{}", """{"data":""}""")]
    // Fixed arrays get that many defaults; uint8[] goes as base64, as rosbridge sends it.
    [InlineData("sensor_msgs/Image", """{"height":2,"data":[1,2]}""", """{"header":{"seq":0,"stamp":{"secs":0,"nsecs":0},"frame_id":""},"height":2,"width":0,"encoding":"","is_bigendian":0,"step":0,"data":[1,2]}""")]
    [InlineData("sensor_msgs/msg/Image", """{"data":"AQI="}""", """{"header":{"stamp":{"sec":0,"nanosec":0},"frame_id":""},"height":0,"width":0,"encoding":"","is_bigendian":0,"step":0,"data":"AQI="}""")]
    [InlineData("sensor_msgs/CameraInfo", """{"D":[0.5]}""", """{"header":{"seq":0,"stamp":{"secs":0,"nsecs":0},"frame_id":""},"height":0,"width":0,"distortion_model":"","D":[0.5],"K":[0,0,0,0,0,0,0,0,0],"R":[0,0,0,0,0,0,0,0,0],"P":[0,0,0,0,0,0,0,0,0,0,0,0],"binning_x":0,"binning_y":0,"roi":{"x_offset":0,"y_offset":0,"height":0,"width":0,"do_rectify":false}}""")]
    // A ROS 2 client may use the short name too: a message that fits only ROS 2's definition is read as ROS 2.
    [InlineData("std_msgs/Header", """{"stamp":{"sec":5,"nanosec":6},"frame_id":"map"}""", """{"stamp":{"sec":5,"nanosec":6},"frame_id":"map"}""")]
    // rosbridge's ROS 2 branch also reads secs and nsecs; the subscriber gets ROS 2's names.
    [InlineData("std_msgs/msg/Header", """{"stamp":{"secs":5,"nsecs":6}}""", """{"stamp":{"sec":5,"nanosec":6},"frame_id":""}""")]
    // An integer is taken for a float, as rosbridge casts it; a duration's seconds may be negative.
    [InlineData("std_msgs/Duration", """{"data":{"secs":-2}}""", """{"data":{"secs":-2,"nsecs":0}}""")]
    [InlineData("std_msgs/msg/ColorRGBA", """{"r":1,"a":0.5}""", """{"r":1,"g":0,"b":0,"a":0.5}""")]
    public async Task Missing_fields_arrive_filled_with_their_defaults_in_definition_order(string type, string msg, string expected)
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, type);

        await pair.Talker.SendTextAsync($$"""{"op":"publish","topic":"{{pair.Topic}}","msg":{{msg}}}""");
        JsonElement delivered = await pair.Listener.ExpectAsync("publish");

        Assert.Equal(expected, delivered.GetProperty("msg").GetRawText());
        Assert.Empty(await pair.Talker.CaughtUpAsync());
    }

    [Fact]
    public async Task A_header_published_without_a_stamp_is_stamped_with_the_current_time_as_rosbridge_does()
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, "std_msgs/Header");
        long before = DateTimeOffset.UtcNow.ToUnixTimeSeconds();

        await pair.Talker.SendAsync(new { op = "publish", topic = pair.Topic, msg = new { frame_id = "map" } });
        JsonElement msg = (await pair.Listener.ExpectAsync("publish")).GetProperty("msg");
        long after = DateTimeOffset.UtcNow.ToUnixTimeSeconds();

        long secs = msg.GetProperty("stamp").GetProperty("secs").GetInt64();
        Assert.InRange(secs, before, after);
        Assert.Equal(0, msg.GetProperty("seq").GetInt64());
        Assert.Equal("map", msg.Str("frame_id"));
    }

    [Fact]
    public async Task A_time_given_as_now_is_the_current_time_and_a_time_message_is_read_as_a_time()
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, "builtin_interfaces/msg/Time");
        long before = DateTimeOffset.UtcNow.ToUnixTimeSeconds();

        await pair.Talker.SendAsync(new { op = "publish", topic = pair.Topic, msg = new { secs = 3 } });
        JsonElement given = (await pair.Listener.ExpectAsync("publish")).GetProperty("msg");
        await pair.Talker.SendTextAsync($$"""{"op":"publish","topic":"{{pair.Topic}}","msg":"now"}""");
        JsonElement whole = (await pair.Listener.ExpectAsync("publish")).GetProperty("msg");
        await using Pair stamped = await Pair.OpenAsync(bridge.Uri, "geometry_msgs/msg/PointStamped");
        await stamped.Talker.SendAsync(new { op = "publish", topic = stamped.Topic, msg = new { header = new { stamp = "now" } } });
        JsonElement now = (await stamped.Listener.ExpectAsync("publish")).GetProperty("msg").GetProperty("header").GetProperty("stamp");
        long after = DateTimeOffset.UtcNow.ToUnixTimeSeconds();

        // As rosbridge's ROS 2 branch: a Time message is read as a time, secs for sec, "now" for now.
        Assert.Equal("""{"sec":3,"nanosec":0}""", given.GetRawText());
        Assert.InRange(whole.GetProperty("sec").GetInt64(), before, after);
        Assert.InRange(now.GetProperty("sec").GetInt64(), before, after);
        Assert.InRange(now.GetProperty("nanosec").GetInt64(), 0, 999_999_999);
    }

    [Fact]
    public async Task A_message_of_a_type_without_a_definition_is_relayed_untouched()
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, "rossharp_unknown_msgs/Anything");
        const string Msg = """{"whatever":[1,"two",null],"n":1.0,"nested":{"deep":true}}""";

        await pair.Talker.SendTextAsync($$"""{"op":"publish","topic":"{{pair.Topic}}","msg":{{Msg}}}""");
        JsonElement delivered = await pair.Listener.ExpectAsync("publish");

        Assert.Equal(Msg, delivered.GetProperty("msg").GetRawText());
        Assert.Empty(await pair.Talker.CaughtUpAsync());
    }

    [Fact]
    public async Task A_message_of_a_type_without_a_definition_arrives_in_the_same_bytes_it_was_sent_in()
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, "rossharp_unknown_msgs/Anything");
        // Spacing, a character past ASCII, and an escape: the bridge relays the bytes, it rewrites none.
        const string Msg = "{ \"text\" : \"grüße \\u00e9\\/\", \"list\": [1 ,2] }";

        await pair.Talker.SendTextAsync($$"""{"op":"publish","topic":"{{pair.Topic}}","msg":{{Msg}}}""");
        (_, byte[] frame) = await pair.Listener.ReceiveFrameAsync();

        Assert.Equal($$"""{"op":"publish","topic":"{{pair.Topic}}","msg":{{Msg}}}""", Encoding.UTF8.GetString(frame));
    }

    [Fact]
    public async Task A_large_image_is_relayed_with_its_pixels_byte_for_byte_and_its_missing_fields_completed()
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, "sensor_msgs/msg/Image");
        byte[] pixels = Pixels(256 * 1024);
        string data = Convert.ToBase64String(pixels);

        await pair.Talker.SendTextAsync($$$"""{"op":"publish","topic":"{{{pair.Topic}}}","msg":{"height":256,"width":1024,"data":"{{{data}}}"}}""");
        (_, byte[] frame) = await pair.Listener.ReceiveFrameAsync();

        string expected = $$$"""{"op":"publish","topic":"{{{pair.Topic}}}","msg":{"header":{"stamp":{"sec":0,"nanosec":0},"frame_id":""},"height":256,"width":1024,"encoding":"","is_bigendian":0,"step":0,"data":"{{{data}}}"}}""";
        Assert.Equal(expected, Encoding.UTF8.GetString(frame));
    }

    [Theory]
    // One bad character deep inside, past what is checked the slow way.
    [InlineData(100_000, "!")]
    // A length no base64 text has.
    [InlineData(100_000, "A")]
    [InlineData(10, "!")]
    public async Task A_large_image_whose_data_is_not_base64_is_refused_and_not_relayed(int at, string insert)
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, "sensor_msgs/msg/Image");
        string data = Convert.ToBase64String(Pixels(256 * 1024)).Insert(at, insert);

        await pair.Talker.SendTextAsync($$$"""{"op":"publish","topic":"{{{pair.Topic}}}","msg":{"data":"{{{data}}}"}}""");
        JsonElement status = await pair.Talker.ExpectAsync("status");

        Assert.Contains("needs base64 text or a list of uint8 (uint8[]) for field 'data', but got a string that is not base64", status.Str("msg"));
        Assert.Empty(await pair.Listener.CaughtUpAsync());
    }

    [Theory]
    [InlineData(3)]
    [InlineData(256 * 1024)]
    public async Task Base64_written_with_json_escapes_is_read_as_the_same_pixels(int size)
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, "sensor_msgs/msg/Image");
        byte[] pixels = Pixels(size);
        // JSON lets "/" be written "\/"; base64 has many.
        string escaped = Convert.ToBase64String(pixels).Replace("/", "\\/", StringComparison.Ordinal).Replace("A", "\\u0041", StringComparison.Ordinal);

        await pair.Talker.SendTextAsync($$$"""{"op":"publish","topic":"{{{pair.Topic}}}","msg":{"data":"{{{escaped}}}"}}""");
        JsonElement delivered = await pair.Listener.ExpectAsync("publish");

        Assert.Equal(pixels, delivered.GetProperty("msg").GetProperty("data").GetBytesFromBase64());
    }

    // Every byte value, so the base64 has every character, '/' and '+' included.
    private static byte[] Pixels(int size)
    {
        var pixels = new byte[size];
        for (int i = 0; i < size; i++)
        {
            pixels[i] = (byte)(i * 31 + i / 256);
        }

        return pixels;
    }

    [Fact]
    public async Task A_service_call_with_a_wrong_request_field_fails_for_the_caller_and_never_reaches_the_provider()
    {
        string service = Names.Unique("/add_two_ints");
        await using RawClient provider = await RawClient.ConnectAsync(bridge.Uri);
        await provider.SendAsync(new { op = "advertise_service", service, type = "example_interfaces/srv/AddTwoInts" });
        Assert.Empty(await provider.CaughtUpAsync());
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);

        await caller.SendAsync(new { op = "call_service", id = "bad-field", service, args = new { a = 1, c = 2 } });
        JsonElement failed = await caller.ExpectAsync("service_response");
        JsonElement status = await caller.ExpectAsync("status");
        await caller.SendAsync(new { op = "call_service", id = "bad-type", service, args = new { a = "1" } });
        JsonElement mistyped = await caller.ExpectAsync("service_response");
        await caller.ExpectAsync("status");

        Assert.Equal("bad-field", failed.Str("id"));
        Assert.False(failed.GetProperty("result").GetBoolean());
        Assert.Contains("example_interfaces/srv/AddTwoInts_Request has no field 'c'", failed.Str("values"));
        Assert.Equal("error", status.Str("level"));
        Assert.Contains("'c'", status.Str("msg"));
        Assert.False(mistyped.GetProperty("result").GetBoolean());
        Assert.Contains("for field 'a'", mistyped.Str("values"));
        Assert.Empty(await provider.CaughtUpAsync());

        // The connection stays usable: a good call reaches the provider, completed; a list is read as the fields in order.
        await caller.SendAsync(new { op = "call_service", id = "partial", service, args = new { a = 1 } });
        JsonElement partial = await provider.ExpectAsync("call_service");
        await caller.SendAsync(new { op = "call_service", id = "positional", service, args = new[] { 3, 4 } });
        JsonElement positional = await provider.ExpectAsync("call_service");

        Assert.Equal("""{"a":1,"b":0}""", partial.GetProperty("args").GetRawText());
        Assert.Equal("""{"a":3,"b":4}""", positional.GetProperty("args").GetRawText());
    }

    [Fact]
    public async Task A_service_response_of_the_wrong_type_fails_the_call_and_a_partial_one_is_completed()
    {
        string service = Names.Unique("/trigger");
        await using RawClient provider = await RawClient.ConnectAsync(bridge.Uri);
        await provider.SendAsync(new { op = "advertise_service", service, type = "std_srvs/Trigger" });
        Assert.Empty(await provider.CaughtUpAsync());
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);

        await caller.SendAsync(new { op = "call_service", id = "one", service });
        JsonElement first = await provider.ExpectAsync("call_service");
        await provider.SendAsync(new { op = "service_response", id = first.Str("id"), service, values = new { success = "yes" }, result = true });
        JsonElement refused = await caller.ExpectAsync("service_response");
        JsonElement status = await provider.ExpectAsync("status");
        await caller.SendAsync(new { op = "call_service", id = "two", service });
        JsonElement second = await provider.ExpectAsync("call_service");
        await provider.SendAsync(new { op = "service_response", id = second.Str("id"), service, values = new { message = "done" }, result = true });
        JsonElement answered = await caller.ExpectAsync("service_response");

        Assert.Equal("{}", first.GetProperty("args").GetRawText());
        Assert.False(refused.GetProperty("result").GetBoolean());
        Assert.Contains("field 'success'", refused.Str("values"));
        Assert.Contains("std_srvs/TriggerResponse needs true or false (bool) for field 'success'", status.Str("msg"));
        Assert.True(answered.GetProperty("result").GetBoolean());
        Assert.Equal("""{"success":false,"message":"done"}""", answered.GetProperty("values").GetRawText());
    }

    [Fact]
    public async Task Goals_feedback_and_results_of_a_known_action_are_checked_and_completed()
    {
        const string Type = "action_tutorials_interfaces/action/Fibonacci";
        string action = Names.Unique("/fibonacci");
        await using RawClient server = await RawClient.ConnectAsync(bridge.Uri);
        await server.SendAsync(new { op = "advertise_action", action, type = Type });
        Assert.Empty(await server.CaughtUpAsync());
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);

        await client.SendAsync(new { op = "send_action_goal", id = "bad", action, action_type = Type, args = new { order = "ten" } });
        JsonElement refused = await client.ExpectAsync("action_result");
        JsonElement status = await client.ExpectAsync("status");
        Assert.Empty(await server.CaughtUpAsync());
        await client.SendAsync(new { op = "send_action_goal", id = "good", action, action_type = Type, feedback = true });
        JsonElement goal = await server.ExpectAsync("send_action_goal");
        string goalId = goal.Str("id")!;
        await server.SendAsync(new { op = "action_feedback", action, id = goalId, values = new { partial_sequence = new[] { 0.5 } } });
        JsonElement feedbackRefused = await server.ExpectAsync("status");
        await server.SendAsync(new { op = "action_feedback", action, id = goalId, values = new { } });
        JsonElement feedback = await client.ExpectAsync("action_feedback");
        await server.SendAsync(new { op = "action_result", action, id = goalId, values = new { sequence = new[] { 0, 1, 1 } }, status = 4, result = true });
        JsonElement result = await client.ExpectAsync("action_result");

        Assert.Equal("bad", refused.Str("id"));
        Assert.False(refused.GetProperty("result").GetBoolean());
        Assert.Equal(0, refused.GetProperty("status").GetInt32());
        Assert.Contains("action_tutorials_interfaces/action/Fibonacci_Goal needs an integer", refused.Str("values"));
        Assert.Contains("for field 'order'", status.Str("msg"));
        Assert.Equal("""{"order":0}""", goal.GetProperty("args").GetRawText());
        Assert.Contains("for field 'partial_sequence[0]'", feedbackRefused.Str("msg"));
        Assert.Equal("""{"partial_sequence":[]}""", feedback.GetProperty("values").GetRawText());
        Assert.Equal(4, result.GetProperty("status").GetInt32());
        Assert.Equal("""{"sequence":[0,1,1]}""", result.GetProperty("values").GetRawText());
    }

    [Fact]
    public async Task A_ros1_actionlib_goal_topic_is_checked_by_the_wrappers_derived_from_the_action_file()
    {
        await using Pair pair = await Pair.OpenAsync(bridge.Uri, "actionlib_tutorials/FibonacciActionGoal");

        await pair.Talker.SendAsync(new { op = "publish", topic = pair.Topic, msg = new { goal = new { order = 5, speed = 1 } } });
        JsonElement status = await pair.Talker.ExpectAsync("status");
        await pair.Talker.SendAsync(new { op = "publish", topic = pair.Topic, msg = new { goal_id = new { id = "g1" }, goal = new { order = 5 } } });
        JsonElement msg = (await pair.Listener.ExpectAsync("publish")).GetProperty("msg");

        Assert.Contains("actionlib_tutorials/FibonacciActionGoal has no field 'goal.speed'", status.Str("msg"));
        Assert.Equal("""{"stamp":{"secs":0,"nsecs":0},"id":"g1"}""", msg.GetProperty("goal_id").GetRawText());
        Assert.Equal("""{"order":5}""", msg.GetProperty("goal").GetRawText());
    }

    /// <summary>A talker that advertises a topic of a type and a listener subscribed to it, both raw.</summary>
    private sealed class Pair : IAsyncDisposable
    {
        private Pair(string topic, RawClient talker, RawClient listener)
        {
            Topic = topic;
            Talker = talker;
            Listener = listener;
        }

        public string Topic { get; }

        public RawClient Talker { get; }

        public RawClient Listener { get; }

        public static async Task<Pair> OpenAsync(Uri uri, string type)
        {
            string topic = Names.Unique("/typed");
            RawClient listener = await RawClient.ConnectAsync(uri);
            await listener.SendAsync(new { op = "subscribe", topic, type });
            Assert.Empty(await listener.CaughtUpAsync());
            RawClient talker = await RawClient.ConnectAsync(uri);
            await talker.SendAsync(new { op = "advertise", topic, type });
            Assert.Empty(await talker.CaughtUpAsync());
            return new Pair(topic, talker, listener);
        }

        public async ValueTask DisposeAsync()
        {
            await Talker.DisposeAsync();
            await Listener.DisposeAsync();
        }
    }
}

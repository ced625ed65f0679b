namespace RosSharp.Tests.Bridge;

using System.Text.Json;
using System.Threading.Tasks;
using Xunit;

/// <summary>
/// A short type name (<c>sensor_msgs/Image</c>) is completed in the shape of the dialect the client
/// speaks, as the real bridges take it: a client that has written a ROS 2 name (or sent an action
/// operation) gets ROS 2's type, reported as <c>sensor_msgs/msg/Image</c>; a client that has not keeps
/// ROS 1's, reported as it wrote it.
/// </summary>
[TestKind(Kind.Integration)]
public class TypeNameDialectTests : IClassFixture<BridgeFixture>
{
    private readonly BridgeFixture bridge;

    public TypeNameDialectTests(BridgeFixture bridge)
    {
        this.bridge = bridge;
    }

    [Fact]
    public async Task A_ros2_clients_short_image_type_is_filled_with_ros2s_defaults_and_a_ros1_clients_with_ros1s()
    {
        string ros2Topic = Names.Unique("/ros2_image"), ros1Topic = Names.Unique("/ros1_image");
        await using RawClient ros2 = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient ros1 = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient listener = await RawClient.ConnectAsync(bridge.Uri);

        // The ROS 2 client says so by a name in the ROS 2 form, then uses the short one.
        await ros2.SendAsync(new { op = "subscribe", topic = Names.Unique("/any"), type = "std_msgs/msg/Bool" });
        await ros2.SendAsync(new { op = "advertise", topic = ros2Topic, type = "sensor_msgs/Image" });
        await ros1.SendAsync(new { op = "advertise", topic = ros1Topic, type = "sensor_msgs/Image" });
        Assert.Empty(await ros2.CaughtUpAsync());
        Assert.Empty(await ros1.CaughtUpAsync());
        await listener.SendAsync(new { op = "subscribe", topic = ros2Topic });
        await listener.SendAsync(new { op = "subscribe", topic = ros1Topic });
        Assert.Empty(await listener.CaughtUpAsync());

        // A message that fits both dialects' definitions: the client's dialect decides its defaults.
        await ros2.SendAsync(new { op = "publish", topic = ros2Topic, msg = new { height = 2 } });
        JsonElement fromRos2 = (await listener.ExpectAsync("publish")).GetProperty("msg");
        await ros1.SendAsync(new { op = "publish", topic = ros1Topic, msg = new { height = 2 } });
        JsonElement fromRos1 = (await listener.ExpectAsync("publish")).GetProperty("msg");

        Assert.Equal("""{"stamp":{"sec":0,"nanosec":0},"frame_id":""}""", fromRos2.GetProperty("header").GetRawText());
        Assert.Equal("""{"seq":0,"stamp":{"secs":0,"nsecs":0},"frame_id":""}""", fromRos1.GetProperty("header").GetRawText());
        Assert.Equal(2, fromRos2.GetProperty("height").GetInt32());
    }

    [Fact]
    public async Task A_topic_established_by_a_ros2_client_with_a_short_name_is_reported_with_the_ros2_name()
    {
        string ros2Topic = Names.Unique("/ros2_string"), ros1Topic = Names.Unique("/ros1_string");
        await using RawClient ros2 = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient ros1 = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient other = await RawClient.ConnectAsync(bridge.Uri);
        await ros2.SendAsync(new { op = "advertise", topic = Names.Unique("/any"), type = "std_msgs/msg/Bool" });
        await ros2.SendAsync(new { op = "advertise", topic = ros2Topic, type = "std_msgs/String" });
        await ros1.SendAsync(new { op = "advertise", topic = ros1Topic, type = "std_msgs/String" });
        Assert.Empty(await ros2.CaughtUpAsync());
        Assert.Empty(await ros1.CaughtUpAsync());

        await other.SendAsync(new { op = "subscribe", topic = ros2Topic, type = "std_msgs/Int32" });
        JsonElement onRos2Topic = await other.ExpectAsync("status");
        await other.SendAsync(new { op = "subscribe", topic = ros1Topic, type = "std_msgs/Int32" });
        JsonElement onRos1Topic = await other.ExpectAsync("status");

        Assert.Contains($"topic {ros2Topic} is already established with type std_msgs/msg/String;", onRos2Topic.Str("msg"));
        Assert.Contains($"topic {ros1Topic} is already established with type std_msgs/String;", onRos1Topic.Str("msg"));
    }

    [Fact]
    public async Task A_short_action_type_reaches_the_advertiser_as_ros2_names_it()
    {
        string action = Names.Unique("/fibonacci");
        await using RawClient server = await RawClient.ConnectAsync(bridge.Uri);
        await server.SendAsync(new { op = "advertise_action", action, type = "action_tutorials_interfaces/Fibonacci" });
        Assert.Empty(await server.CaughtUpAsync());
        await using RawClient client = await RawClient.ConnectAsync(bridge.Uri);

        await client.SendAsync(new { op = "send_action_goal", id = "g", action, action_type = "action_tutorials_interfaces/Fibonacci", args = new { order = 3 } });
        JsonElement goal = await server.ExpectAsync("send_action_goal");

        Assert.Equal("action_tutorials_interfaces/action/Fibonacci", goal.Str("action_type"));
    }
}

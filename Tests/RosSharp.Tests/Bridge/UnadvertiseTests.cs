namespace RosSharp.Tests.Bridge;

using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// <c>unadvertise</c> matched as rosbridge_server matches it (ROS 1 and ROS 2
/// capabilities/advertise.py): no id withdraws all of the client's advertisements of the topic,
/// an id withdraws only the advertisement made under it, and any other id leaves it in place.
/// </summary>
[TestKind(Kind.Integration)]
public class UnadvertiseTests : IClassFixture<BridgeFixture>
{
    private readonly BridgeFixture bridge;

    public UnadvertiseTests(BridgeFixture bridge)
    {
        this.bridge = bridge;
    }

    [Fact]
    public async Task A_sockets_unadvertise_removes_its_publisher_from_the_bridge()
    {
        string topic = Names.Unique("/withdrawn");
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri);
        string id = talker.Advertise<Std.String>(topic);
        await talker.CaughtUpAsync();
        Assert.True(await IsHeldAsync(topic));

        talker.Unadvertise(id);
        await talker.CaughtUpAsync();

        Assert.False(await IsHeldAsync(topic));
    }

    [Fact]
    public async Task A_socket_that_advertised_a_topic_twice_keeps_it_until_both_are_withdrawn()
    {
        string topic = Names.Unique("/advertised_twice");
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri);
        string first = talker.Advertise<Std.String>(topic);
        string second = talker.Advertise<Std.String>(topic);

        talker.Unadvertise(first);
        await talker.CaughtUpAsync();
        Assert.True(await IsHeldAsync(topic));
        talker.Publish(second, new Std.String { data = "still mine" });

        talker.Unadvertise(second);
        await talker.CaughtUpAsync();
        Assert.False(await IsHeldAsync(topic));
    }

    [Fact]
    public async Task An_unadvertise_under_a_foreign_id_leaves_the_advertisement_in_place()
    {
        string topic = Names.Unique("/kept");
        await using RawClient talker = await RawClient.ConnectAsync(bridge.Uri);
        await talker.SendAsync(new { op = "set_level", level = "warning" });
        await talker.SendAsync(new { op = "advertise", id = "adv-1", topic, type = "std_msgs/String" });

        // The real bridge's behaviour: an id it did not advertise under removes nothing. It says
        // nothing either; this bridge says so with a warning, to a client that asked for warnings.
        await talker.SendAsync(new { op = "unadvertise", id = "unadvertise:other", topic });

        JsonElement warning = Assert.Single(await talker.CaughtUpAsync());
        Assert.Equal("status", warning.Str("op"));
        Assert.Equal("warning", warning.Str("level"));
        Assert.Equal("unadvertise:other", warning.Str("id"));
        Assert.True(await IsHeldAsync(topic));

        await talker.SendAsync(new { op = "unadvertise", id = "adv-1", topic });
        Assert.Empty(await talker.CaughtUpAsync());
        Assert.False(await IsHeldAsync(topic));
    }

    [Fact]
    public async Task Of_two_advertisements_one_id_withdraws_its_own_and_no_id_withdraws_the_rest()
    {
        string topic = Names.Unique("/twice_advertised");
        await using RawClient talker = await RawClient.ConnectAsync(bridge.Uri);
        await talker.SendAsync(new { op = "advertise", id = "adv-1", topic, type = "std_msgs/String" });
        await talker.SendAsync(new { op = "advertise", id = "adv-2", topic, type = "std_msgs/String" });

        await talker.SendAsync(new { op = "unadvertise", id = "adv-1", topic });
        Assert.Empty(await talker.CaughtUpAsync());
        Assert.True(await IsHeldAsync(topic));

        await talker.SendAsync(new { op = "unadvertise", topic });
        Assert.Empty(await talker.CaughtUpAsync());
        Assert.False(await IsHeldAsync(topic));
    }

    /// <summary>
    /// Whether the bridge still has a std_msgs/String publisher on <paramref name="topic"/>: it
    /// refuses another type only while someone advertises (or subscribes to) the topic.
    /// </summary>
    private async Task<bool> IsHeldAsync(string topic)
    {
        await using RawClient probe = await RawClient.ConnectAsync(bridge.Uri);
        await probe.SendAsync(new { op = "advertise", id = "probe", topic, type = "std_msgs/Int32" });
        JsonElement[] answers = (await probe.CaughtUpAsync()).ToArray();
        if (answers.Length == 0)
        {
            // Taken: give the topic back before the next probe, not whenever the disconnect lands.
            await probe.SendAsync(new { op = "unadvertise", id = "probe", topic });
            Assert.Empty(await probe.CaughtUpAsync());
            return false;
        }

        JsonElement refused = Assert.Single(answers);
        Assert.Equal("error", refused.Str("level"));
        Assert.Contains("std_msgs/String", refused.Str("msg"));
        return true;
    }
}

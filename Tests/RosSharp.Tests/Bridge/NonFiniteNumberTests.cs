namespace RosSharp.Tests.Bridge;

using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;

/// <summary>
/// NaN and ±Infinity through the bridge: JSON has no such numbers. Clients send Python's bare
/// words (rosbridge reads them and refuses <c>null</c> in a float); the bridge relays NaN as
/// <c>null</c>, as rosbridge's message conversion writes it, and the infinities as <c>±1e999</c>,
/// which every JSON reader reads as an infinity.
/// </summary>
[TestKind(Kind.Integration)]
public class NonFiniteNumberTests
{
    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task NaN_and_infinities_are_relayed_as_null_and_1e999_and_arrive_as_they_were_sent(string serializer)
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        string topic = Names.Unique("/non_finite");
        await using RawClient raw = await RawClient.ConnectAsync(bridge.Uri);
        await raw.SendAsync(new { op = "subscribe", topic });
        await raw.CaughtUpAsync();
        await using RosSocket listener = await BridgeClient.ConnectAsync(bridge.Uri);
        var received = new Inbox<SerializerValueTests.Numbers>();
        listener.Subscribe<SerializerValueTests.Numbers>(topic, received.Add);
        await listener.CaughtUpAsync();
        await using RosSocket talker = await BridgeClient.ConnectAsync(bridge.Uri, serializer == "newtonsoft" ? SerializerEnum.Newtonsoft_JSON : SerializerEnum.Microsoft);
        string advertisement = talker.Advertise<SerializerValueTests.Numbers>(topic);

        await Wait.ForAsync(talker.PublishAsync(advertisement, new SerializerValueTests.Numbers
        {
            d = double.NaN,
            f = float.PositiveInfinity,
            maybe_d = double.NegativeInfinity,
            ds = new[] { 1.5, double.NaN, double.NegativeInfinity },
            fs = new[] { float.NaN },
        }).AsTask(), "a publish");
        JsonElement relayed = (await raw.ExpectAsync("publish")).GetProperty("msg");
        SerializerValueTests.Numbers back = await received.NextAsync();

        Assert.Equal("""{"d":null,"f":1e999,"maybe_d":-1e999,"ds":[1.5,null,-1e999],"fs":[null]}""", relayed.GetRawText());
        Assert.True(double.IsNaN(back.d));
        Assert.Equal(float.PositiveInfinity, back.f);
        Assert.Equal(double.NegativeInfinity, back.maybe_d);
        Assert.Equal(1.5, back.ds[0]);
        Assert.True(double.IsNaN(back.ds[1]));
        Assert.Equal(double.NegativeInfinity, back.ds[2]);
        Assert.True(float.IsNaN(Assert.Single(back.fs)));
    }

    [Fact]
    public async Task A_typed_topic_takes_the_bare_words_in_a_float_and_relays_them_but_still_refuses_a_null()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        string topic = Names.Unique("/non_finite_typed");
        await using RawClient subscriber = await RawClient.ConnectAsync(bridge.Uri);
        await subscriber.SendAsync(new { op = "subscribe", topic, type = "std_msgs/Float64" });
        await subscriber.CaughtUpAsync();
        await using RawClient publisher = await RawClient.ConnectAsync(bridge.Uri);
        await publisher.SendAsync(new { op = "advertise", topic, type = "std_msgs/Float64" });
        await publisher.CaughtUpAsync();

        await publisher.SendTextAsync("{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":{\"data\":NaN}}");
        Assert.Equal("""{"data":null}""", (await subscriber.ExpectAsync("publish")).GetProperty("msg").GetRawText());
        await publisher.SendTextAsync("{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":{\"data\":-Infinity}}");
        Assert.Equal("""{"data":-1e999}""", (await subscriber.ExpectAsync("publish")).GetProperty("msg").GetRawText());

        await publisher.SendTextAsync("{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":{\"data\":null}}");
        JsonElement status = await publisher.ExpectAsync("status");
        Assert.Contains("data", status.GetProperty("msg").GetString(), System.StringComparison.Ordinal);
        await publisher.SendTextAsync("{\"op\":\"publish\",\"topic\":\"" + topic + "\",\"msg\":{\"data\":2.5}}");
        Assert.Equal("""{"data":2.5}""", (await subscriber.ExpectAsync("publish")).GetProperty("msg").GetRawText());
    }
}

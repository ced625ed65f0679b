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
/// NaN and ±Infinity through the bridge: JSON has no such numbers, and rosbridge's
/// message_conversion.py writes a float that is one of them as <c>null</c>.
/// </summary>
[TestKind(Kind.Integration)]
public class NonFiniteNumberTests
{
    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task NaN_and_infinities_travel_as_null_and_arrive_as_NaN(string serializer)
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

        Assert.Equal("""{"d":null,"f":null,"maybe_d":null,"ds":[1.5,null,null],"fs":[null]}""", relayed.GetRawText());
        Assert.True(double.IsNaN(back.d));
        Assert.True(float.IsNaN(back.f));
        Assert.Null(back.maybe_d);
        Assert.Equal(1.5, back.ds[0]);
        Assert.True(back.ds.Skip(1).All(double.IsNaN));
        Assert.True(float.IsNaN(Assert.Single(back.fs)));
    }
}

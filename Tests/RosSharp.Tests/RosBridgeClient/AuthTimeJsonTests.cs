namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Text;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;

/// <summary>
/// <c>t</c> and <c>end</c> of an <c>auth</c> as rosbridge reads them: its ROS 1 server turns each into
/// <c>rospy.Time(msg['t'])</c>, which takes a number of seconds and breaks on an object, so the
/// auth was never checked and the connection closed.
/// </summary>
[TestKind(Kind.Unit)]
public class AuthTimeJsonTests
{
    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void An_auth_made_by_RosAuthentication_carries_t_and_end_as_the_whole_seconds_its_mac_covers(string serializer)
    {
        Authentication auth = RosAuthentication.Create("0123456789abcdef", "10.0.0.2", "10.0.0.1", "admin", "r4nd", DateTimeOffset.FromUnixTimeMilliseconds(1_700_000_000_750), DateTimeOffset.FromUnixTimeSeconds(1_700_000_600));

        string json = Encoding.UTF8.GetString(SerializerCases.ByName(serializer).Serialize(auth));

        Assert.Contains("\"t\":1700000000,", json, StringComparison.Ordinal);
        Assert.EndsWith("\"end\":1700000600}", json, StringComparison.Ordinal);
        Assert.Equal(RosAuthentication.ComputeMac("0123456789abcdef", "10.0.0.2", "10.0.0.1", "r4nd", 1_700_000_000, "admin", 1_700_000_600), auth.mac);
    }

    [Theory]
    [InlineData("microsoft", "1700000000", 1_700_000_000, 0)]
    [InlineData("newtonsoft", "1700000000", 1_700_000_000, 0)]
    [InlineData("microsoft", "1700000000.25", 1_700_000_000, 250_000_000)]
    [InlineData("newtonsoft", "1700000000.25", 1_700_000_000, 250_000_000)]
    [InlineData("microsoft", "{\"secs\":1700000000,\"nsecs\":5}", 1_700_000_000, 5)]
    [InlineData("newtonsoft", "{\"secs\":1700000000,\"nsecs\":5}", 1_700_000_000, 5)]
    [InlineData("microsoft", "{\"sec\":1700000000,\"nanosec\":7}", 1_700_000_000, 7)]
    [InlineData("newtonsoft", "{\"sec\":1700000000,\"nanosec\":7}", 1_700_000_000, 7)]
    [InlineData("microsoft", "-0.5", -1, 500_000_000)]
    [InlineData("newtonsoft", "-0.5", -1, 500_000_000)]
    public void An_auth_time_is_read_from_seconds_whole_or_fractional_and_from_the_object_forms_of_earlier_clients(string serializer, string json, long secs, long nsecs)
    {
        AuthTime time = SerializerCases.ByName(serializer).Deserialize<AuthTime>(Encoding.UTF8.GetBytes(json));

        Assert.Equal(secs, time.secs);
        Assert.Equal(nsecs, time.nsecs);
    }

    [Theory]
    [InlineData("microsoft", "\"1700000000\"")]
    [InlineData("newtonsoft", "\"1700000000\"")]
    [InlineData("microsoft", "[1700000000]")]
    [InlineData("newtonsoft", "[1700000000]")]
    public void An_auth_time_that_is_neither_a_number_nor_an_object_is_refused_with_the_serializers_error(string serializer, string json)
    {
        Assert.Throws<RosSerializationException>(() => SerializerCases.ByName(serializer).Deserialize<AuthTime>(Encoding.UTF8.GetBytes(json)));
    }
}

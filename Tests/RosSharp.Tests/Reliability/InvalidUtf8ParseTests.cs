namespace RosSharp.Tests.Reliability;

using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;
using static RosSharp.Tests.Reliability.InvalidUtf8FrameTests;

/// <summary>Text that is not UTF-8, handed to each serializer directly: both refuse it in the same words.</summary>
[TestKind(Kind.Unit)]
public class InvalidUtf8ParseTests
{
    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void Both_serializers_refuse_invalid_utf8_in_the_same_words(string serializer)
    {
        var error = Assert.Throws<RosSerializationException>(() => SerializerCases.ByName(serializer).Parse(BadPublish("/t")));

        Assert.Equal("The message is not valid UTF-8.", error.Message);
    }
}

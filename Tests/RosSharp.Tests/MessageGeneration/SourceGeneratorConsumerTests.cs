namespace RosSharp.Tests.MessageGeneration;

using System.Text;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.MessageTypes.RossharpConsumer;
using RosSharp.RosBridgeClient.MessageTypes.RossharpLegacy;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.SourceGeneratorConsumer;
using Xunit;

/// <summary>
/// Tests/SourceGeneratorConsumer uses the generator as a project does (an analyzer reference, the
/// props, its definitions as AdditionalFiles); its classes were written by the compiler at its build.
/// </summary>
[TestKind(Kind.Unit)]
public class SourceGeneratorConsumerTests
{
    // In memory, no I/O: no timeout, as the parser's tests.
    [Fact]
    public void The_consumers_ros2_message_has_its_name_defaults_and_the_wire_shape_of_its_definition()
    {
        Assert.Equal("rossharp_consumer_msgs/msg/Reading", Message.GetRosMessageName(typeof(Reading)));
        Assert.Equal("m", new Reading().unit);

        foreach (ISerializer serializer in new ISerializer[] { MicrosoftSerializer.Instance, NewtonsoftSerializer.Instance })
        {
            Assert.Equal("{\"value\":1.5,\"unit\":\"cm\",\"samples\":[14,16]}", Encoding.UTF8.GetString(serializer.Serialize(Readings.Sample())));
        }
    }

    [Fact]
    public void The_consumers_action_and_ros1_message_are_generated_in_their_dialects()
    {
        Assert.Equal("rossharp_consumer_msgs/action/CountdownGoal", Message.GetRosMessageName(typeof(CountdownGoal)));
        Assert.Equal(3, Readings.Goal(3).from);
        Assert.NotNull(typeof(CountdownAction));
        Assert.Equal("rossharp_legacy_msgs/Legacy", Message.GetRosMessageName(typeof(Legacy)));
        Assert.Equal(3, Readings.Level);
        Assert.Equal(
            "{\"label\":\"x\"}",
            Encoding.UTF8.GetString(MicrosoftSerializer.Instance.Serialize(Readings.Labelled("x"))));
    }
}

namespace RosSharp.Tests.Properties;

using System.Text;
using System.Text.RegularExpressions;
using CsCheck;
using RosSharp.Bridge.Types;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>
/// The embedded bridge's type check as a property: what our serializer writes for any message of a
/// type passes the check of that type's definition as the same message, and the same message with one number
/// field made a string is refused.
/// </summary>
[TestKind(Kind.Unit)]
public class TypeCheckProperties
{
    private const int Iterations = 200;

    [Fact]
    public void A_generated_laser_scan_passes_its_definitions_check_as_itself_and_a_mistyped_field_is_refused() =>
        Checked(Generators.FiniteLaserScan, "sensor_msgs/LaserScan", "angle_min");

    [Fact]
    public void A_generated_joint_state_passes_its_definitions_check_as_itself_and_a_mistyped_field_is_refused() =>
        Checked(Generators.FiniteJointState, "sensor_msgs/JointState", "seq");

    [Fact]
    public void A_generated_image_passes_its_definitions_check_as_itself_and_a_mistyped_field_is_refused() =>
        Checked(Generators.Image, "sensor_msgs/Image", "width");

    private static void Checked<T>(Gen<T> messages, string type, string numberField)
        where T : Message
    {
        MessageConformer conformer = TypeRegistry.Standard.Message(type) ?? throw new Xunit.Sdk.XunitException($"{type} is not known to the bridge");
        messages.Sample(
            message =>
            {
                string json = Encoding.UTF8.GetString(MicrosoftSerializer.Instance.Serialize(message));

                // The check may write a string's characters as escapes; read back, it is the same message.
                string conformed = conformer.Conform(new RawJson(json)).Text;
                Assert.Equal(json, Encoding.UTF8.GetString(MicrosoftSerializer.Instance.Serialize(MicrosoftSerializer.Instance.Deserialize<T>(Encoding.UTF8.GetBytes(conformed)))));

                string mistyped = new Regex($"\"{numberField}\":[^,}}]+").Replace(json, $"\"{numberField}\":\"not a number\"", 1);
                Assert.NotEqual(json, mistyped);
                Assert.Throws<ConformanceException>(() => conformer.Conform(new RawJson(mistyped)));
            },
            iter: Iterations);
    }
}

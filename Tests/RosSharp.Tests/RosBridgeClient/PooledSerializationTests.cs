namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using System.Buffers;
using System.Linq;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;

/// <summary>
/// A publish on a built-in transport is serialized into a pooled array, so a loop of large ones
/// leaves no large-object garbage; what goes on the wire must be exactly what
/// <see cref="MicrosoftSerializer.Serialize{T}"/> (or <see cref="NewtonsoftSerializer.Serialize{T}"/>) writes.
/// </summary>
public class PooledSerializationTests
{
    [Theory]
    [InlineData("microsoft")]
    [InlineData("newtonsoft")]
    public void Every_message_type_serializes_into_a_pooled_array_byte_for_byte_as_into_a_fresh_one(string serializer)
    {
        Type[] types = SampleMessages.ConcreteMessageTypes(typeof(RosSharp.RosBridgeClient.MessageTypes.Std.String).Assembly).ToArray();
        Assert.NotEmpty(types);
        foreach (Type type in types)
        {
            var publication = new Publication { id = "publish:/t:1", topic = "/t", msg = (Message)SampleMessages.Create(type) };
            AssertSame(serializer, publication, type.FullName!);
        }
    }

    [Theory]
    [InlineData("microsoft")]
    [InlineData("newtonsoft")]
    public void A_megabyte_image_and_non_finite_numbers_serialize_into_a_pooled_array_as_into_a_fresh_one(string serializer)
    {
        var image = new ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image { encoding = "mono8", data = Enumerable.Range(0, 1024 * 1024).Select(i => (byte)i).ToArray() };
        AssertSame(serializer, new Publication { id = "publish:/image:1", topic = "/image", msg = image }, "a 1 MiB image");
        AssertSame(serializer, new Publication { id = "publish:/n:1", topic = "/n", msg = new SerializerValueTests.Numbers { d = double.NaN, f = float.PositiveInfinity, ds = new[] { 1.5, double.NegativeInfinity } } }, "non-finite numbers");
    }

    [Theory]
    [InlineData("microsoft")]
    [InlineData("newtonsoft")]
    public void Text_past_ascii_serializes_into_a_pooled_array_as_into_a_fresh_one_wherever_it_falls(string serializer)
    {
        // Newtonsoft's pooled path gathers characters in chunks of 1,024 before encoding them:
        // a surrogate pair or a multi-byte character may fall on either side of any boundary.
        for (int pad = 1000; pad < 1040; pad++)
        {
            string text = new string('x', pad) + "grüße 😀 \"quoted\" \u2028 " + new string('y', 3000) + "😀" + "\ud800 lone";
            var publication = new Publication { id = "publish:/s:1", topic = "/s", msg = new RosSharp.RosBridgeClient.MessageTypes.Std.String { data = text } };
            AssertSame(serializer, publication, $"text after {pad} characters");
        }
    }

    private static void AssertSame(string serializer, Publication publication, string what)
    {
        bool newtonsoft = serializer == "newtonsoft";
        byte[] fresh = newtonsoft ? NewtonsoftSerializer.Instance.Serialize(publication) : MicrosoftSerializer.Instance.Serialize(publication);
        (byte[] rented, int length) = newtonsoft ? NewtonsoftSerializer.SerializePooled(publication) : MicrosoftSerializer.SerializePooled(publication);
        try
        {
            Assert.True(fresh.AsSpan().SequenceEqual(rented.AsSpan(0, length)), $"{what}: the pooled JSON differs");
        }
        finally
        {
            ArrayPool<byte>.Shared.Return(rented);
        }
    }
}

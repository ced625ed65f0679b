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
/// <see cref="MicrosoftSerializer.Serialize{T}"/> writes.
/// </summary>
public class PooledSerializationTests
{
    [Fact]
    public void Every_message_type_serializes_into_a_pooled_array_byte_for_byte_as_into_a_fresh_one()
    {
        Type[] types = SampleMessages.ConcreteMessageTypes(typeof(RosSharp.RosBridgeClient.MessageTypes.Std.String).Assembly).ToArray();
        Assert.NotEmpty(types);
        foreach (Type type in types)
        {
            var publication = new Publication { id = "publish:/t:1", topic = "/t", msg = (Message)SampleMessages.Create(type) };
            AssertSame(publication, type.FullName!);
        }
    }

    [Fact]
    public void A_megabyte_image_and_non_finite_numbers_serialize_into_a_pooled_array_as_into_a_fresh_one()
    {
        var image = new ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image { encoding = "mono8", data = Enumerable.Range(0, 1024 * 1024).Select(i => (byte)i).ToArray() };
        AssertSame(new Publication { id = "publish:/image:1", topic = "/image", msg = image }, "a 1 MiB image");
        AssertSame(new Publication { id = "publish:/n:1", topic = "/n", msg = new SerializerValueTests.Numbers { d = double.NaN, f = float.PositiveInfinity, ds = new[] { 1.5, double.NegativeInfinity } } }, "non-finite numbers");
    }

    private static void AssertSame(Publication publication, string what)
    {
        byte[] fresh = MicrosoftSerializer.Instance.Serialize(publication);
        (byte[] rented, int length) = MicrosoftSerializer.SerializePooled(publication);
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

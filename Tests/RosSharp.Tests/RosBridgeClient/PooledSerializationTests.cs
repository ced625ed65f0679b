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
[TestKind(Kind.Unit)]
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

    [Fact]
    public void Both_serializers_write_the_same_pooled_frame_for_images_escapes_non_finite_numbers_and_nested_arrays()
    {
        var publications = new (string What, Message Message)[]
        {
            ("a 1 MiB image", new ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image { height = 1024, width = 1024, step = 1024, encoding = "mono8", data = Enumerable.Range(0, 1024 * 1024).Select(i => (byte)(i * 31)).ToArray() }),
            ("escapes", new RosSharp.RosBridgeClient.MessageTypes.Std.String { data = "\"q\" \\ / \b\f\n\r\t \u0001\u001f \u007f \u2028 é 😀 \ud800 lone \udc00" }),
            ("an empty text", new RosSharp.RosBridgeClient.MessageTypes.Std.String { data = string.Empty }),
            ("numbers at their edges", new SerializerValueTests.Numbers
            {
                d = -0.0,
                f = float.MaxValue,
                maybe_d = double.Epsilon,
                maybe_f = float.NaN,
                ds = new[] { 0.1, 1e21, 1e-7, double.MaxValue, double.NaN, double.NegativeInfinity, 5, -2.5e-300 },
                fs = new[] { 0.1f, 1e-7f, float.Epsilon, float.MinValue, float.PositiveInfinity, 3f, 16777217f },
            }),
            ("a laser scan", new ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.LaserScan
            {
                header = new ros2::RosSharp.RosBridgeClient.MessageTypes.Std.Header { frame_id = "laser" },
                angle_min = -2.35619f,
                angle_increment = 0.00436332f,
                ranges = Enumerable.Range(0, 1080).Select(i => i % 60 == 59 ? float.PositiveInfinity : 0.5f + (i * 7919 % 3001 / 257f)).ToArray(),
                intensities = Enumerable.Range(0, 1080).Select(i => (float)(i * 104729 % 10007 / 9.7)).ToArray(),
            }),
            ("a point cloud, an array of messages", new ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.PointCloud2
            {
                fields = new[]
                {
                    new ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.PointField { name = "x", offset = 0, datatype = 7, count = 1 },
                    new ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.PointField { name = "rgb", offset = 12, datatype = 7, count = 1 },
                },
                point_step = 16,
                data = Enumerable.Range(0, 4096).Select(i => (byte)i).ToArray(),
            }),
        };
        foreach ((string what, Message message) in publications)
        {
            var publication = new Publication { id = "publish:/t:1", topic = "/t \"x\"", msg = message };
            (byte[] microsoft, int microsoftLength) = MicrosoftSerializer.SerializePooled(publication);
            (byte[] newtonsoft, int newtonsoftLength) = NewtonsoftSerializer.SerializePooled(publication);
            try
            {
                Assert.True(microsoft.AsSpan(0, microsoftLength).SequenceEqual(newtonsoft.AsSpan(0, newtonsoftLength)), $"{what}: the serializers' pooled JSON differs");
            }
            finally
            {
                ArrayPool<byte>.Shared.Return(microsoft);
                ArrayPool<byte>.Shared.Return(newtonsoft);
            }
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

namespace RosSharp.Tests.Properties;

using System;
using System.Buffers;
using System.Text;
using CsCheck;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.MessageTypes.Sensor;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>
/// The serializers as properties over generated messages, shrunk to the smallest failing one: both
/// write the same bytes, each reads what either wrote back to the same values (floats to the bit,
/// non-finite ones included), and the pooled publish path writes what the plain one does.
/// </summary>
[TestKind(Kind.Unit)]
public class SerializerProperties
{
    private const int Iterations = 200;
    private static readonly ISerializer[] Both = { MicrosoftSerializer.Instance, NewtonsoftSerializer.Instance };

    [Fact]
    public void A_laser_scan_round_trips_through_both_serializers_with_every_range_to_the_bit() =>
        Generators.LaserScan.Sample(
            scan =>
            {
                foreach (LaserScan back in RoundTrips(scan))
                {
                    AssertSame(scan.angle_min, back.angle_min);
                    AssertSame(scan.angle_increment, back.angle_increment);
                    AssertSame(scan.range_max, back.range_max);
                    AssertSame(scan.ranges, back.ranges);
                    AssertSame(scan.intensities, back.intensities);
                    Assert.Equal(scan.header.frame_id, back.header.frame_id);
                    Assert.Equal(scan.header.seq, back.header.seq);
                }
            },
            iter: Iterations);

    /// <summary>The first failure these properties found, shrunk: a scan with an infinite range came back with NaN (written as null).</summary>
    [Fact]
    public void The_shrunk_scan_whose_infinite_range_came_back_as_NaN_round_trips() =>
        Generators.LaserScan.Sample(
            scan =>
            {
                foreach (LaserScan back in RoundTrips(scan))
                {
                    AssertSame(scan.range_max, back.range_max);
                    AssertSame(scan.ranges, back.ranges);
                }
            },
            seed: "4d8baCn39pp4");

    [Fact]
    public void A_joint_state_round_trips_with_its_names_and_doubles() =>
        Generators.JointState.Sample(
            state =>
            {
                foreach (JointState back in RoundTrips(state))
                {
                    Assert.Equal(state.name, back.name);
                    AssertSame(state.position, back.position);
                    AssertSame(state.effort, back.effort);
                    Assert.Empty(back.velocity);
                }
            },
            iter: Iterations);

    [Fact]
    public void An_image_round_trips_with_its_bytes() =>
        Generators.Image.Sample(
            image =>
            {
                foreach (Image back in RoundTrips(image))
                {
                    Assert.Equal(image.data, back.data);
                    Assert.Equal(image.encoding, back.encoding);
                    Assert.Equal(image.width, back.width);
                }
            },
            iter: Iterations);

    [Fact]
    public void Strings_with_escapes_control_characters_and_characters_outside_the_BMP_round_trip() =>
        Generators.String.Sample(
            message =>
            {
                foreach (RosSharp.RosBridgeClient.MessageTypes.Std.String back in RoundTrips(message))
                {
                    Assert.Equal(message.data, back.data);
                }
            },
            iter: Iterations * 5);

    [Fact]
    public void Integers_at_every_width_and_bools_round_trip() =>
        Generators.Integers.Sample(
            values =>
            {
                foreach (var back in RoundTrips(values.Signed))
                {
                    Assert.Equal(values.Signed.data, back.data);
                }

                foreach (var back in RoundTrips(values.Unsigned))
                {
                    Assert.Equal(values.Unsigned.data, back.data);
                }

                foreach (var back in RoundTrips(values.Small))
                {
                    Assert.Equal(values.Small.data, back.data);
                }

                foreach (var back in RoundTrips(values.Flag))
                {
                    Assert.Equal(values.Flag.data, back.data);
                }
            },
            iter: Iterations * 5);

    [Fact]
    public void The_pooled_publish_frame_is_the_plain_serializers_frame_byte_for_byte() =>
        Generators.LaserScan.Sample(
            scan =>
            {
                var publication = new Publication { id = "publish:/scan:1", topic = "/scan", msg = scan };
                AssertPooled(MicrosoftSerializer.Instance.Serialize(publication), MicrosoftSerializer.SerializePooled(publication));
                AssertPooled(NewtonsoftSerializer.Instance.Serialize(publication), NewtonsoftSerializer.SerializePooled(publication));
            },
            iter: Iterations);

    /// <summary>
    /// Checks that both serializers write <paramref name="message"/> alike and that what they write
    /// reads back, with either, to a message written the same again; gives each read-back message.
    /// </summary>
    private static T[] RoundTrips<T>(T message)
        where T : Message
    {
        byte[] written = Both[0].Serialize(message);
        Assert.Equal(Encoding.UTF8.GetString(written), Encoding.UTF8.GetString(Both[1].Serialize(message)));
        var back = new T[Both.Length];
        for (int i = 0; i < Both.Length; i++)
        {
            back[i] = Both[i].Deserialize<T>(written);
            Assert.Equal(Encoding.UTF8.GetString(written), Encoding.UTF8.GetString(Both[i].Serialize(back[i])));
        }

        return back;
    }

    private static void AssertPooled(byte[] plain, (byte[] Buffer, int Length) pooled)
    {
        try
        {
            Assert.Equal(Encoding.UTF8.GetString(plain), Encoding.UTF8.GetString(pooled.Buffer, 0, pooled.Length));
        }
        finally
        {
            ArrayPool<byte>.Shared.Return(pooled.Buffer);
        }
    }

    private static void AssertSame(float expected, float actual) =>
        Assert.True(float.IsNaN(expected) ? float.IsNaN(actual) : BitConverter.SingleToInt32Bits(expected) == BitConverter.SingleToInt32Bits(actual), $"{expected:R} came back as {actual:R}");

    private static void AssertSame(double expected, double actual) =>
        Assert.True(double.IsNaN(expected) ? double.IsNaN(actual) : BitConverter.DoubleToInt64Bits(expected) == BitConverter.DoubleToInt64Bits(actual), $"{expected:R} came back as {actual:R}");

    private static void AssertSame(float[] expected, float[] actual)
    {
        Assert.Equal(expected.Length, actual.Length);
        for (int i = 0; i < expected.Length; i++)
        {
            AssertSame(expected[i], actual[i]);
        }
    }

    private static void AssertSame(double[] expected, double[] actual)
    {
        Assert.Equal(expected.Length, actual.Length);
        for (int i = 0; i < expected.Length; i++)
        {
            AssertSame(expected[i], actual[i]);
        }
    }
}

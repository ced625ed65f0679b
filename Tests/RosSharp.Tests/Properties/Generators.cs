namespace RosSharp.Tests.Properties;

using System;
using System.Linq;
using CsCheck;
using RosSharp.RosBridgeClient.MessageTypes.Sensor;
using RosSharp.RosBridgeClient.MessageTypes.Std;
using StdInt64 = RosSharp.RosBridgeClient.MessageTypes.Std.Int64;
using StdString = RosSharp.RosBridgeClient.MessageTypes.Std.String;
using StdUInt64 = RosSharp.RosBridgeClient.MessageTypes.Std.UInt64;

/// <summary>Generators of message values for the property tests: every field kind, with the values that break serializers.</summary>
internal static class Generators
{
    /// <summary>
    /// Doubles: ordinary ones, any bit pattern, and the ones that need care (non-finite, extremes).
    /// Not negative zero: Newtonsoft's reader takes the literal <c>-0</c> for the integer 0 before
    /// any converter sees it, so the sign is lost there (System.Text.Json keeps it); a known gap.
    /// </summary>
    public static readonly Gen<double> Double = Gen.Frequency(
        (4, (IGen<double>)Gen.Double[-1e6, 1e6]),
        (2, Gen.Double),
        (2, Gen.OneOf(new[] { double.NaN, double.PositiveInfinity, double.NegativeInfinity, 0.0, double.MaxValue, double.MinValue, double.Epsilon, 1e21, 1e-7, 0.1 })))
        .Select(value => BitConverter.DoubleToInt64Bits(value) == BitConverter.DoubleToInt64Bits(-0.0) ? 0.0 : value);

    /// <summary>Floats, as <see cref="Double"/>.</summary>
    public static readonly Gen<float> Float = Gen.Frequency(
        (4, (IGen<float>)Gen.Float[-1e6f, 1e6f]),
        (2, Gen.Float),
        (2, Gen.OneOf(new[] { float.NaN, float.PositiveInfinity, float.NegativeInfinity, 0f, float.MaxValue, float.MinValue, float.Epsilon, 16777217f, 0.1f })))
        .Select(value => BitConverter.SingleToInt32Bits(value) == BitConverter.SingleToInt32Bits(-0f) ? 0f : value);

    /// <summary>
    /// Finite floats only, for the bridge's type check, which reads a frame's bare NaN and Infinity
    /// through its frame parser, not from a message text alone. Not ±float.MaxValue either: its
    /// shortest form, 3.4028235E+38, read as a double lies past rclpy's float32 bound
    /// (3.402823466e+38), which the check applies; a known gap between our writer and that bound.
    /// </summary>
    public static readonly Gen<float> FiniteFloat = Float.Where(value => float.IsFinite(value) && Math.Abs(value) < float.MaxValue);

    /// <summary>Finite doubles only, as <see cref="FiniteFloat"/>.</summary>
    public static readonly Gen<double> FiniteDouble = Double.Where(double.IsFinite);

    /// <summary>Text with what JSON must escape (quotes, backslashes, control characters), non-ASCII and pairs outside the BMP; never a lone surrogate, which UTF-8 cannot hold.</summary>
    public static readonly Gen<string> Text = Gen.Frequency(
        (3, (IGen<char>)Gen.Char['a', 'z']),
        (1, Gen.OneOf(new[] { '"', '\\', '/', '\b', '\f', '\n', '\r', '\t', '\u0000', '\u001f', '\u007f', '\u2028', '\u2029', 'é', '✓', '中' })),
        (1, Gen.Char[' ', '~']))
        .Array[0, 40]
        .Select(Gen.Bool.Array[0, 3], (chars, emoji) => new string(chars) + string.Concat(emoji.Select(wide => wide ? "😀" : "𝄞")));

    /// <summary>A laser scan: float fields, float arrays from empty to a scanner's length, a header with text.</summary>
    public static readonly Gen<LaserScan> LaserScan = LaserScans(Float, float.PositiveInfinity);

    /// <summary>Laser scans with finite values only.</summary>
    public static readonly Gen<LaserScan> FiniteLaserScan = LaserScans(FiniteFloat, 30f);

    /// <summary>A joint state: string and double arrays side by side.</summary>
    public static readonly Gen<JointState> JointState = JointStates(Double);

    /// <summary>Joint states with finite values only.</summary>
    public static readonly Gen<JointState> FiniteJointState = JointStates(FiniteDouble);

    private static Gen<LaserScan> LaserScans(Gen<float> floats, float rangeMax) =>
        Gen.Select(Text, floats, floats, floats.Array[0, 1100], floats.Array[0, 40], Gen.UInt, (frame, min, increment, ranges, intensities, seq) => new LaserScan
        {
            header = new Header { seq = seq, frame_id = frame },
            angle_min = min,
            angle_increment = increment,
            range_max = rangeMax,
            ranges = ranges,
            intensities = intensities,
        });

    private static Gen<JointState> JointStates(Gen<double> doubles) =>
        Gen.Select(Text.Array[0, 12], doubles.Array[0, 12], doubles.Array[0, 3], (names, positions, efforts) => new JointState
        {
            header = new Header { frame_id = "arm" },
            name = names,
            position = positions,
            velocity = Array.Empty<double>(),
            effort = efforts,
        });

    /// <summary>An image: bytes, written as base64, from none to a small frame.</summary>
    public static readonly Gen<Image> Image =
        Gen.Select(Gen.Byte.Array[0, 5000], Gen.UInt[0, 4000], Text, (data, width, encoding) => new Image
        {
            header = new Header { frame_id = "camera" },
            width = width,
            height = 1,
            encoding = encoding,
            step = (uint)data.Length,
            data = data,
        });

    /// <summary>Integers at every width's edges.</summary>
    public static readonly Gen<(StdInt64 Signed, StdUInt64 Unsigned, Int8 Small, Bool Flag)> Integers =
        Gen.Select(Gen.Long, Gen.ULong, Gen.SByte, Gen.Bool, (l, u, s, b) => (new StdInt64 { data = l }, new StdUInt64 { data = u }, new Int8 { data = s }, new Bool { data = b }));

    /// <summary>A plain string message.</summary>
    public static readonly Gen<StdString> String = Text.Select(text => new StdString { data = text });
}

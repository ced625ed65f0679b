namespace RosSharp.RosBridgeClient.MessageTypes.Sensor;

using RosSharp.RosBridgeClient;

/// <summary>ROS 1 <c>sensor_msgs/Image</c>.</summary>
public class Image : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "sensor_msgs/Image";

    /// <summary>Acquisition time and frame.</summary>
    public Std.Header header { get; set; } = new Std.Header();

    /// <summary>Rows.</summary>
    public uint height { get; set; }

    /// <summary>Columns.</summary>
    public uint width { get; set; }

    /// <summary>Pixel encoding, for example <c>rgb8</c>.</summary>
    public string encoding { get; set; } = "";

    /// <summary>Whether the data is big-endian.</summary>
    public byte is_bigendian { get; set; }

    /// <summary>Row length in bytes.</summary>
    public uint step { get; set; }

    /// <summary>Pixels, <c>step * height</c> bytes (base64 on the wire).</summary>
    public byte[] data { get; set; } = System.Array.Empty<byte>();
}

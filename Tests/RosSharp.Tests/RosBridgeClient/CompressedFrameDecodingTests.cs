namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Buffers.Binary;
using System.Formats.Cbor;
using System.IO;
using System.IO.Compression;
using System.Linq;
using System.Text;
using System.Text.Json;
using RosSharp.RosBridgeProtocol.Compression;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Sensor = RosSharp.RosBridgeClient.MessageTypes.Sensor;

/// <summary>
/// The client's decoders on frames built by hand in the shapes the real rosbridge sends
/// (<c>outgoing_message.py</c>, <c>cbor_conversion.py</c>, <c>pngcompression.py</c>), including
/// forms our own bridge never produces: big-endian and half-precision typed arrays, PNG row filters.
/// </summary>
[TestKind(Kind.Unit)]
public class CompressedFrameDecodingTests
{
    // Made by rosbridge's own encoders (ros2 branch): pngcompression.encode with Pillow 9.4, which
    // filters rows adaptively (Sub and Up here), and util/cbor.py's dumps on the dictionaries
    // subscribe.publish and cbor_conversion.extract_cbor_values build (typed arrays as Tag 85 and 78).
    private const string RosbridgePng = "iVBORw0KGgoAAAANSUhEUgAAAAkAAAAKCAIAAADpZ+PpAAAA5ElEQVR4nGOsVsr/ynB6A4NZqMOfL4J/du7cweDh7/f1y6aLe5mW8375YW8V4sy09tSWnb+4Xb9J/WPf/OWHoP0LKaZ/n1m/iOzZw3Dcy8H/H9dLPr5vbrsDOJh37Ld/xhTky83219KESWcLy3/3lcIfPxjusvvMI/DFh8+P6evGTzx/eZgZd7v9Z9kZxCAYvN/jhcCOPa5n//5j4mAQese2++Q/MZ6/n3jWfVr53x9uDhO6QUjmMKEbhGQOY4qOwt8vQXzBH5i/MX39s4eT030D43+GT7tCWCKY0A2CmsPEKTEJAG45fiXKP7N/AAAAAElFTkSuQmCC";
    private const string RosbridgePngText = "eyJvcCI6ICJwdWJsaXNoIiwgInRvcGljIjogIi9jaGF0dGVyIiwgIm1zZyI6IHsiZGF0YSI6ICJoXHUwMGU5bGxvIHdcdTAwZjZybGQsIGEgcm9zYnJpZGdlIHBuZyBvZiBhIHRleHQgbG9uZyBlbm91Z2ggZm9yIHJvd3MgaFx1MDBlOWxsbyB3XHUwMGY2cmxkLCBhIHJvc2JyaWRnZSBwbmcgb2YgYSB0ZXh0IGxvbmcgZW5vdWdoIGZvciByb3dzIGhcdTAwZTlsbG8gd1x1MDBmNnJsZCwgYSByb3NicmlkZ2UgcG5nIG9mIGEgdGV4dCBsb25nIGVub3VnaCBmb3Igcm93cyAifX0=";
    private const string RosbridgeCbor = "o2JvcGdwdWJsaXNoZXRvcGljZy9jYW1lcmFjbXNnq2ZoZWFkZXKiZXN0YW1womNzZWMaZVPxAGduYW5vc2VjBWhmcmFtZV9pZGNjYW1maGVpZ2h0CmV3aWR0aBgeaGVuY29kaW5nZW1vbm84bGlzX2JpZ2VuZGlhbgBkc3RlcBgeZGRhdGFZASwABw4VHCMqMTg/Rk1UW2JpcHd+hYyTmqGor7a9xMvS2eDn7vX8AwoRGB8mLTQ7QklQV15lbHN6gYiPlp2kq7K5wMfO1dzj6vH4/wYNFBsiKTA3PkVMU1phaG92fYSLkpmgp661vMPK0djf5u30+wIJEBceJSwzOkFIT1ZdZGtyeYCHjpWco6qxuL/GzdTb4unw9/4FDBMaISgvNj1ES1JZYGdudXyDipGYn6attLvCydDX3uXs8/oBCA8WHSQrMjlAR05VXGNqcXh/ho2Um6KpsLe+xczT2uHo7/b9BAsSGSAnLjU8Q0pRWF9mbXR7gomQl56lrLO6wcjP1t3k6/L5AAcOFRwjKjE4P0ZNVFtiaXB3foWMk5qhqK+2vcTL0tng5+71/AMKERgfJi1mcmFuZ2Vz2FVMAADAPwAAAMAAAMB/ZmNvdW50c9hOSPn///////9/ZWZsYWdzgvX0ZXNjYWxl+z/QAAAAAAAA";
    private const string RosbridgeCborRaw = "o2JvcGdwdWJsaXNoZXRvcGljZC9yYXdjbXNno2RzZWNzGmVT8QBlbnNlY3MYKmVieXRlc0YCAAAAaGk=";

    [Fact]
    public void A_png_made_by_rosbridges_encoder_unpacks_to_the_text_it_packed()
    {
        byte[] text = PngText.Decode(RosbridgePng, 1 << 20);

        Assert.Equal(Encoding.UTF8.GetString(Convert.FromBase64String(RosbridgePngText)), Encoding.UTF8.GetString(text));
    }

    [Fact]
    public void A_cbor_frame_made_by_rosbridges_encoder_reads_as_the_JSON_rosbridge_would_send()
    {
        string json = Encoding.UTF8.GetString(CborToJson.Convert(Convert.FromBase64String(RosbridgeCbor)));

        string pixels = Convert.ToBase64String(Enumerable.Range(0, 300).Select(i => (byte)(i * 7)).ToArray());
        Assert.Equal(
            """{"op":"publish","topic":"/camera","msg":{"header":{"stamp":{"sec":1700000000,"nanosec":5},"frame_id":"cam"},"height":10,"width":30,"encoding":"mono8","is_bigendian":0,"step":30,"data":"PIXELS","ranges":[1.5,-2,null],"counts":[-7,2147483647],"flags":[true,false],"scale":0.25}}""".Replace("PIXELS", pixels, StringComparison.Ordinal),
            json);
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void A_cbor_raw_frame_made_by_rosbridges_encoder_reads_as_a_serialized_message(string serializer)
    {
        var envelope = SerializerCases.ByName(serializer).Parse(CborToJson.Convert(Convert.FromBase64String(RosbridgeCborRaw)));
        SerializedMessage raw = envelope.GetPayload("msg")!.Deserialize<SerializedMessage>();

        Assert.Equal(("publish", "/raw"), (envelope.Op, envelope.GetString("topic")));
        Assert.Equal(new byte[] { 2, 0, 0, 0, (byte)'h', (byte)'i' }, raw.bytes);
        Assert.Equal((1_700_000_000L, 42L), (raw.secs, raw.nsecs));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void A_cbor_image_publish_with_its_data_as_a_byte_string_reads_as_the_image(string serializer)
    {
        byte[] pixels = Enumerable.Range(0, 1000).Select(i => (byte)(i * 7)).ToArray();
        var w = new CborWriter();
        w.WriteStartMap(3);
        w.WriteTextString("op");
        w.WriteTextString("publish");
        w.WriteTextString("topic");
        w.WriteTextString("/camera");
        w.WriteTextString("msg");
        w.WriteStartMap(7);
        w.WriteTextString("header");
        w.WriteStartMap(3);
        w.WriteTextString("seq");
        w.WriteUInt32(9);
        w.WriteTextString("stamp");
        w.WriteStartMap(2);
        w.WriteTextString("secs");
        w.WriteUInt32(1_700_000_000);
        w.WriteTextString("nsecs");
        w.WriteUInt32(5);
        w.WriteEndMap();
        w.WriteTextString("frame_id");
        w.WriteTextString("cam ✓");
        w.WriteEndMap();
        w.WriteTextString("height");
        w.WriteUInt32(10);
        w.WriteTextString("width");
        w.WriteUInt32(100);
        w.WriteTextString("encoding");
        w.WriteTextString("mono8");
        w.WriteTextString("is_bigendian");
        w.WriteUInt32(0);
        w.WriteTextString("step");
        w.WriteUInt32(100);
        w.WriteTextString("data");
        w.WriteByteString(pixels);
        w.WriteEndMap();
        w.WriteEndMap();
        byte[] frame = w.Encode();

        Assert.True(CborToJson.IsCborMap(frame));
        var envelope = SerializerCases.ByName(serializer).Parse(CborToJson.Convert(frame));
        Assert.Equal("publish", envelope.Op);
        Assert.Equal("/camera", envelope.GetString("topic"));
        Sensor.Image image = envelope.GetPayload("msg")!.Deserialize<Sensor.Image>();
        Assert.Equal(pixels, image.data);
        Assert.Equal((10u, 100u, 100u, "mono8"), (image.height, image.width, image.step, image.encoding));
        Assert.Equal((9u, 1_700_000_000u, 5u, "cam ✓"), (image.header.seq, image.header.stamp.secs, image.header.stamp.nsecs, image.header.frame_id));
    }

    [Fact]
    public void Every_typed_array_tag_a_ROS_type_can_need_reads_as_a_list_of_its_numbers()
    {
        var w = new CborWriter();
        w.WriteStartMap(null);
        Tagged(w, "u16le", 69, Le16(1, 65535));
        Tagged(w, "u32le", 70, Le32(1, uint.MaxValue));
        Tagged(w, "u64le", 71, Le64(1, ulong.MaxValue));
        Tagged(w, "i8", 72, new byte[] { 0x80, 0x7F, 0xFF });
        Tagged(w, "i16le", 77, Le16(0x8000, 2));
        Tagged(w, "i32le", 78, Le32(0x80000000, 0xFFFFFFFF));
        Tagged(w, "i64le", 79, Le64(0x8000000000000000, 3));
        Tagged(w, "f32le", 85, Concat(Single(1.5f, little: true), Single(float.NaN, little: true)));
        Tagged(w, "f64le", 86, Concat(Double(-0.25, little: true), Double(double.PositiveInfinity, little: true)));
        Tagged(w, "u16be", 65, new byte[] { 0x01, 0x02 });
        Tagged(w, "u32be", 66, new byte[] { 0, 0, 1, 0 });
        Tagged(w, "u64be", 67, new byte[] { 0, 0, 0, 0, 0, 0, 1, 1 });
        Tagged(w, "i16be", 73, new byte[] { 0xFF, 0xFE });
        Tagged(w, "i32be", 74, new byte[] { 0xFF, 0xFF, 0xFF, 0xFD });
        Tagged(w, "i64be", 75, new byte[] { 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFC });
        Tagged(w, "f32be", 81, Single(2.5f, little: false));
        Tagged(w, "f64be", 82, Double(0.1, little: false));
        Tagged(w, "f16be", 80, new byte[] { 0x3C, 0x00, 0xC0, 0x00 });
        Tagged(w, "f16le", 84, new byte[] { 0x00, 0x38 });
        Tagged(w, "u8", 64, new byte[] { 1, 2, 3 });
        Tagged(w, "u8clamped", 68, new byte[] { 255 });
        w.WriteTextString("bytes");
        w.WriteByteString(new byte[] { 0, 255 });
        w.WriteEndMap();

        string json = Encoding.UTF8.GetString(CborToJson.Convert(w.Encode()));

        Assert.Equal(
            """{"u16le":[1,65535],"u32le":[1,4294967295],"u64le":[1,18446744073709551615],"i8":[-128,127,-1],"i16le":[-32768,2],"i32le":[-2147483648,-1],"i64le":[-9223372036854775808,3],"f32le":[1.5,null],"f64le":[-0.25,null],"u16be":[258],"u32be":[256],"u64be":[257],"i16be":[-2],"i32be":[-3],"i64be":[-4],"f32be":[2.5],"f64be":[0.1],"f16be":[1,-2],"f16le":[0.5],"u8":"AQID","u8clamped":"/w==","bytes":"AP8="}""",
            json);
    }

    [Fact]
    public void Plain_cbor_values_read_as_their_JSON_kinds()
    {
        var w = new CborWriter();
        w.WriteStartMap(8);
        w.WriteTextString("int");
        w.WriteInt64(-5);
        w.WriteTextString("big");
        w.WriteUInt64(ulong.MaxValue);
        w.WriteTextString("float");
        w.WriteDouble(3.25);
        w.WriteTextString("nan");
        w.WriteDouble(double.NaN);
        w.WriteTextString("text");
        w.WriteTextString("a\"b\n");
        w.WriteTextString("flags");
        w.WriteStartArray(2);
        w.WriteBoolean(true);
        w.WriteBoolean(false);
        w.WriteEndArray();
        w.WriteTextString("none");
        w.WriteNull();
        w.WriteTextString("dated");
        w.WriteTag(CborTag.UnixTimeSeconds);
        w.WriteInt32(12);
        w.WriteEndMap();

        Assert.Equal(
            """{"int":-5,"big":18446744073709551615,"float":3.25,"nan":null,"text":"a\"b\n","flags":[true,false],"none":null,"dated":12}""",
            Encoding.UTF8.GetString(CborToJson.Convert(w.Encode())));
    }

    [Fact]
    public void Malformed_cbor_is_refused_with_a_format_error()
    {
        var w = new CborWriter();
        w.WriteStartMap(1);
        w.WriteTextString("data");
        w.WriteByteString(new byte[100]);
        w.WriteEndMap();
        byte[] whole = w.Encode();

        Assert.Throws<FormatException>(() => CborToJson.Convert(whole.AsMemory(0, whole.Length - 10)));
        Assert.Throws<FormatException>(() => CborToJson.Convert(Concat(whole, new byte[] { 0 })));
        Assert.Throws<FormatException>(() => CborToJson.Convert(new byte[] { 0xA1, 0x01, 0x02 })); // an integer key
        Assert.Throws<FormatException>(() => CborToJson.Convert(Map(x => Tagged(x, "v", 78, new byte[3])))); // not whole int32s
        Assert.Throws<FormatException>(() => CborToJson.Convert(Map(x => Tagged(x, "v", 76, new byte[2])))); // reserved
        Assert.Throws<FormatException>(() => CborToJson.Convert(Map(x => Tagged(x, "v", 83, new byte[16])))); // float128
        Assert.Throws<FormatException>(() => CborToJson.Convert(Concat(new byte[] { 0xA1, 0x61, (byte)'k' }, Enumerable.Repeat((byte)0x81, 300).Append((byte)0x00).ToArray()))); // nested 300 deep
    }

    [Theory]
    [InlineData(0)]
    [InlineData(1)]
    [InlineData(2)]
    [InlineData(3)]
    [InlineData(4)]
    public void A_png_whose_rows_use_any_filter_unpacks_to_its_text_without_the_padding(int filter)
    {
        string json = """{"op":"publish","topic":"/chatter","msg":{"data":"héllo wörld, a text long enough for several rows of pixels"}}""";
        byte[] text = Encoding.UTF8.GetBytes(json);
        int width = (int)Math.Floor(Math.Sqrt(text.Length / 3.0));
        int height = (int)Math.Ceiling(text.Length / 3.0 / width);
        byte[] padded = text.Concat(Enumerable.Repeat((byte)'\n', (width * height * 3) - text.Length)).ToArray();

        byte[] png = BuildPng(padded, width, height, row => (byte)(row == 0 ? filter : (filter + row) % 5));

        Assert.Equal(json, Encoding.UTF8.GetString(PngText.Decode(Convert.ToBase64String(png), 1 << 20)));
    }

    [Fact]
    public void A_png_declaring_more_pixels_than_a_message_may_have_is_refused_before_inflating()
    {
        byte[] png = BuildPng(new byte[3], 1, 1, _ => 0, declaredWidth: 100_000, declaredHeight: 100_000);

        FormatException refused = Assert.Throws<FormatException>(() => PngText.Decode(Convert.ToBase64String(png), 64L * 1024 * 1024));
        Assert.Contains("100000", refused.Message);
    }

    [Fact]
    public void A_png_with_a_broken_chunk_or_too_little_data_is_refused()
    {
        byte[] text = Encoding.UTF8.GetBytes("{\"op\":\"publish\"}\n\n");
        byte[] png = BuildPng(text, 3, 2, _ => 0);
        byte[] corrupt = (byte[])png.Clone();
        corrupt[20] ^= 1; // inside IHDR: its CRC no longer matches

        Assert.Throws<FormatException>(() => PngText.Decode(Convert.ToBase64String(corrupt), 1 << 20));
        Assert.Throws<FormatException>(() => PngText.Decode(Convert.ToBase64String(BuildPng(text, 3, 2, _ => 0, declaredHeight: 3)), 1 << 20));
        Assert.Throws<FormatException>(() => PngText.Decode(Convert.ToBase64String(png.AsSpan(0, png.Length - 12).ToArray()), 1 << 20));
    }

    private static byte[] BuildPng(byte[] pixels, int width, int height, Func<int, byte> filterOfRow, int? declaredWidth = null, int? declaredHeight = null)
    {
        int stride = width * 3;
        using var raw = new MemoryStream();
        using (var zlib = new ZLibStream(raw, CompressionLevel.Fastest, leaveOpen: true))
        {
            for (int row = 0; row < height; row++)
            {
                byte filter = filterOfRow(row);
                zlib.WriteByte(filter);
                for (int i = 0; i < stride; i++)
                {
                    int x = pixels[(row * stride) + i];
                    int a = i >= 3 ? pixels[(row * stride) + i - 3] : 0;
                    int b = row > 0 ? pixels[((row - 1) * stride) + i] : 0;
                    int c = row > 0 && i >= 3 ? pixels[((row - 1) * stride) + i - 3] : 0;
                    int predicted = filter switch { 0 => 0, 1 => a, 2 => b, 3 => (a + b) >> 1, _ => PngText.Paeth(a, b, c) };
                    zlib.WriteByte((byte)(x - predicted));
                }
            }
        }

        using var file = new MemoryStream();
        file.Write(PngText.Signature);
        byte[] header = new byte[13];
        BinaryPrimitives.WriteInt32BigEndian(header, declaredWidth ?? width);
        BinaryPrimitives.WriteInt32BigEndian(header.AsSpan(4), declaredHeight ?? height);
        header[8] = 8;
        header[9] = 2;
        Chunk(file, "IHDR", header);
        Chunk(file, "IDAT", raw.ToArray());
        Chunk(file, "IEND", Array.Empty<byte>());
        return file.ToArray();
    }

    private static void Chunk(Stream file, string type, byte[] data)
    {
        byte[] typeAndData = Encoding.ASCII.GetBytes(type).Concat(data).ToArray();
        byte[] number = new byte[4];
        BinaryPrimitives.WriteInt32BigEndian(number, data.Length);
        file.Write(number);
        file.Write(typeAndData);
        BinaryPrimitives.WriteUInt32BigEndian(number, Crc32.Append(0, typeAndData));
        file.Write(number);
    }

    private static byte[] Map(Action<CborWriter> fill)
    {
        var w = new CborWriter();
        w.WriteStartMap(null);
        fill(w);
        w.WriteEndMap();
        return w.Encode();
    }

    private static void Tagged(CborWriter w, string name, ulong tag, byte[] bytes)
    {
        w.WriteTextString(name);
        w.WriteTag((CborTag)tag);
        w.WriteByteString(bytes);
    }

    private static byte[] Le16(params ushort[] values) => values.SelectMany(v => BitConverter.GetBytes(v)).ToArray();

    private static byte[] Le16(int a, int b) => Le16((ushort)a, (ushort)b);

    private static byte[] Le32(params uint[] values) => values.SelectMany(v => BitConverter.GetBytes(v)).ToArray();

    private static byte[] Le64(params ulong[] values) => values.SelectMany(v => BitConverter.GetBytes(v)).ToArray();

    // BitConverter writes the machine's order, little-endian on every platform .NET runs tests on.
    private static byte[] Single(float value, bool little) => Ordered(BitConverter.GetBytes(value), little);

    private static byte[] Double(double value, bool little) => Ordered(BitConverter.GetBytes(value), little);

    private static byte[] Ordered(byte[] littleEndian, bool little) => little ? littleEndian : littleEndian.Reverse().ToArray();

    private static byte[] Concat(byte[] a, byte[] b) => a.Concat(b).ToArray();
}

namespace RosSharp.Bridge.Compression;

using System;
using System.Buffers.Text;
using System.Collections.Generic;
using System.Formats.Cbor;
using System.Runtime.InteropServices;
using System.Text.Json;
using RosSharp.Bridge.Types;
using RosSharp.MessageGeneration;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// Writes a <c>publish</c> as rosbridge's <c>compression: "cbor"</c> does
/// (<c>internal/cbor_conversion.py</c>, <c>outgoing_message.py</c>): one CBOR map
/// <c>{op, topic, msg}</c>, the message's fields by their ROS types — strings as text, integers as
/// integers, <c>float32</c>/<c>float64</c> as 64-bit floats, <c>uint8[]</c>/<c>char[]</c> as one
/// byte string (decoded from the JSON's base64 once, straight into the frame), other numeric
/// arrays as little-endian RFC 8746 typed arrays, times as maps. The bridge has the message as the
/// JSON that was published, checked against the topic's type (<see cref="MessageShape"/>); where
/// it has no type, or a value does not fit it, values are encoded from their JSON kind: integers
/// as integers, other numbers as 64-bit floats, strings, booleans, maps, arrays, <c>null</c>.
/// </summary>
/// <remarks>
/// rosbridge fails on fixed-size arrays here (ROS 1 takes them for lists of messages, ROS 2 for
/// messages): this bridge writes them as the variable-length ones, a byte string or a typed array.
/// </remarks>
internal static class JsonToCbor
{
    private static readonly byte[] Op = "op"u8.ToArray();
    private static readonly byte[] PublishOp = "publish"u8.ToArray();
    private static readonly byte[] TopicKey = "topic"u8.ToArray();
    private static readonly byte[] MsgKey = "msg"u8.ToArray();

    /// <summary>
    /// The CBOR frame of a publish of <paramref name="msg"/> on <paramref name="topic"/>, its
    /// fields typed by the first of <paramref name="shapes"/> the message fits (rosbridge's short
    /// names may have a definition in each dialect), else by their JSON kinds.
    /// </summary>
    /// <param name="topic">The topic.</param>
    /// <param name="msg">The message as published, checked against its type.</param>
    /// <param name="shapes">The topic type's definitions, or <c>null</c>.</param>
    /// <param name="sizeHint">The JSON's length: the frame is about as long.</param>
    public static byte[] Publish(string topic, JsonElement msg, IReadOnlyList<MessageShape>? shapes, int sizeHint)
    {
        using var output = new CborOutput(sizeHint);
        output.WriteMapHeader(3);
        output.WriteText(Op);
        output.WriteText(PublishOp);
        output.WriteText(TopicKey);
        output.WriteText(topic);
        output.WriteText(MsgKey);
        MessageShape? shape = null;
        foreach (MessageShape candidate in shapes ?? Array.Empty<MessageShape>())
        {
            if (Fits(candidate, msg))
            {
                shape = candidate;
                break;
            }
        }

        if (shape is null)
        {
            WriteValue(output, msg);
        }
        else
        {
            WriteMessage(output, shape, msg);
        }

        return output.ToArray();
    }

    /// <summary>The CBOR frame of a cbor-raw publish: <c>msg</c> is <c>{secs, nsecs, bytes}</c>, as rosbridge writes it.</summary>
    public static byte[] RawPublish(string topic, byte[] serialized, DateTimeOffset now)
    {
        long ticks = now.UtcTicks - DateTimeOffset.UnixEpoch.UtcTicks;
        var writer = new CborWriter(CborConformanceMode.Lax, convertIndefiniteLengthEncodings: false, initialCapacity: serialized.Length + 64);
        writer.WriteStartMap(3);
        writer.WriteTextString("op");
        writer.WriteTextString("publish");
        writer.WriteTextString("topic");
        writer.WriteTextString(topic);
        writer.WriteTextString("msg");
        writer.WriteStartMap(3);
        writer.WriteTextString("secs");
        writer.WriteInt64(ticks / TimeSpan.TicksPerSecond);
        writer.WriteTextString("nsecs");
        writer.WriteInt64(ticks % TimeSpan.TicksPerSecond * 100);
        writer.WriteTextString("bytes");
        writer.WriteByteString(serialized);
        writer.WriteEndMap();
        writer.WriteEndMap();
        return writer.Encode();
    }

    // Whether every field the message has is one of the shape's, nested messages included: the
    // checked JSON fits one of the candidates, and which is told by the field names (ROS 1's
    // seq and secs/nsecs, ROS 2's sec/nanosec).
    private static bool Fits(MessageShape shape, JsonElement message)
    {
        if (message.ValueKind != JsonValueKind.Object)
        {
            return shape.AsTime is not null;
        }

        foreach (JsonProperty property in message.EnumerateObject())
        {
            if (!shape.TryGetField(property.Name, out int index))
            {
                return shape.AsTime is not null && property.Name is "secs" or "nsecs";
            }

            FieldShape field = shape.Fields[index];
            if (field.Element.Message is { } nested)
            {
                JsonElement value = property.Value;
                if (field.Array == ArrayKind.None ? !Fits(nested, value) : value.ValueKind == JsonValueKind.Array && value.GetArrayLength() > 0 && !Fits(nested, value[0]))
                {
                    return false;
                }
            }
        }

        return true;
    }

    private static void WriteMessage(CborOutput output, MessageShape shape, JsonElement message)
    {
        if (message.ValueKind != JsonValueKind.Object)
        {
            WriteValue(output, message);
            return;
        }

        output.WriteMapHeader(CountProperties(message));
        foreach (JsonProperty property in message.EnumerateObject())
        {
            output.WriteText(property.Name);
            if (!shape.TryGetField(property.Name, out int index))
            {
                WriteValue(output, property.Value);
                continue;
            }

            FieldShape field = shape.Fields[index];
            if (field.Array == ArrayKind.None)
            {
                WriteTyped(output, field.Element, property.Value);
            }
            else
            {
                WriteArray(output, field, property.Value);
            }
        }
    }

    private static void WriteTyped(CborOutput output, ValueShape shape, JsonElement value)
    {
        switch (shape.Kind)
        {
            case ValueKind.Float32 or ValueKind.Float64 when value.ValueKind is JsonValueKind.Number or JsonValueKind.Null:
                // rosbridge's float(val): an integer in JSON is a float in CBOR; null (NaN or ±Inf in JSON) is NaN.
                output.WriteDouble(ToDouble(value));
                break;
            case ValueKind.Message when shape.Message is { } nested:
                WriteMessage(output, nested, value);
                break;
            default:
                WriteValue(output, value);
                break;
        }
    }

    private static void WriteArray(CborOutput output, FieldShape field, JsonElement value)
    {
        if (field.Binary && value.ValueKind == JsonValueKind.String && TryWriteBase64(output, value))
        {
            return;
        }

        if (value.ValueKind != JsonValueKind.Array || !TryWritePacked(output, field, value))
        {
            if (value.ValueKind != JsonValueKind.Array)
            {
                WriteValue(output, value);
                return;
            }

            output.WriteArrayHeader(value.GetArrayLength());
            foreach (JsonElement item in value.EnumerateArray())
            {
                WriteTyped(output, field.Element, item);
            }
        }
    }

    /// <summary>A <c>uint8[]</c> sent as base64: decoded once, from the JSON's bytes into the frame's.</summary>
    private static bool TryWriteBase64(CborOutput output, JsonElement value)
    {
        ReadOnlySpan<byte> raw = JsonMarshal.GetRawUtf8Value(value);
        raw = raw.Slice(1, raw.Length - 2);
        if (raw.IndexOf((byte)'\\') >= 0)
        {
            // Escaped (\u002B for +, as some encoders write it): unescaped by the JSON reader first.
            if (!value.TryGetBytesFromBase64(out byte[]? decoded))
            {
                return false;
            }

            decoded.CopyTo(output.StartByteString(decoded.Length));
            output.Advance(decoded.Length);
            return true;
        }

        if (!IsBase64Length(raw, out int length))
        {
            return false;
        }

        Span<byte> target = output.StartByteString(length);
        if (Base64.DecodeFromUtf8(raw, target, out int consumed, out int written) != System.Buffers.OperationStatus.Done || consumed != raw.Length || written != length)
        {
            return false;
        }

        output.Advance(length);
        return true;
    }

    // The decoded length of well-formed, padded base64: the bridge checked the text as rosbridge reads it.
    private static bool IsBase64Length(ReadOnlySpan<byte> base64, out int length)
    {
        length = 0;
        if (base64.Length % 4 != 0)
        {
            return false;
        }

        int padding = base64.Length == 0 ? 0 : base64[^1] == '=' ? (base64[^2] == '=' ? 2 : 1) : 0;
        length = (base64.Length / 4 * 3) - padding;
        return true;
    }

    /// <summary>A numeric array as rosbridge's typed array (a byte string for <c>uint8</c>/<c>char</c>, <c>bool[]</c> and others as lists).</summary>
    private static bool TryWritePacked(CborOutput output, FieldShape field, JsonElement array)
    {
        (ulong tag, int size) = field.Element.Kind switch
        {
            ValueKind.UInt8 when field.Binary => (0UL, 1),
            ValueKind.Int8 => (72UL, 1),
            ValueKind.UInt16 => (69UL, 2),
            ValueKind.UInt32 => (70UL, 4),
            ValueKind.UInt64 => (71UL, 8),
            ValueKind.Int16 => (77UL, 2),
            ValueKind.Int32 => (78UL, 4),
            ValueKind.Int64 => (79UL, 8),
            ValueKind.Float32 => (85UL, 4),
            ValueKind.Float64 => (86UL, 8),
            _ => (0UL, 0),
        };
        if (size == 0)
        {
            return false;
        }

        int count = array.GetArrayLength();
        byte[] packed = System.Buffers.ArrayPool<byte>.Shared.Rent(count * size);
        try
        {
            int offset = 0;
            foreach (JsonElement item in array.EnumerateArray())
            {
                if (!TryPut(item, field.Element.Kind, packed.AsSpan(offset, size)))
                {
                    return false;
                }

                offset += size;
            }

            if (tag != 0)
            {
                output.WriteTag(tag);
            }

            packed.AsSpan(0, offset).CopyTo(output.StartByteString(offset));
            output.Advance(offset);
            return true;
        }
        finally
        {
            System.Buffers.ArrayPool<byte>.Shared.Return(packed);
        }
    }

    private static bool TryPut(JsonElement e, ValueKind kind, Span<byte> s)
    {
        if (kind is ValueKind.Float32 or ValueKind.Float64)
        {
            if (e.ValueKind is not (JsonValueKind.Number or JsonValueKind.Null))
            {
                return false;
            }

            double d = ToDouble(e);
            if (kind == ValueKind.Float32)
            {
                System.Buffers.Binary.BinaryPrimitives.WriteInt32LittleEndian(s, BitConverter.SingleToInt32Bits((float)d));
            }
            else
            {
                System.Buffers.Binary.BinaryPrimitives.WriteInt64LittleEndian(s, BitConverter.DoubleToInt64Bits(d));
            }

            return true;
        }

        if (e.ValueKind != JsonValueKind.Number)
        {
            return false;
        }

        switch (kind)
        {
            case ValueKind.UInt8 when e.TryGetByte(out byte v):
                s[0] = v;
                return true;
            case ValueKind.Int8 when e.TryGetSByte(out sbyte v):
                s[0] = (byte)v;
                return true;
            case ValueKind.UInt16 when e.TryGetUInt16(out ushort v):
                System.Buffers.Binary.BinaryPrimitives.WriteUInt16LittleEndian(s, v);
                return true;
            case ValueKind.UInt32 when e.TryGetUInt32(out uint v):
                System.Buffers.Binary.BinaryPrimitives.WriteUInt32LittleEndian(s, v);
                return true;
            case ValueKind.UInt64 when e.TryGetUInt64(out ulong v):
                System.Buffers.Binary.BinaryPrimitives.WriteUInt64LittleEndian(s, v);
                return true;
            case ValueKind.Int16 when e.TryGetInt16(out short v):
                System.Buffers.Binary.BinaryPrimitives.WriteInt16LittleEndian(s, v);
                return true;
            case ValueKind.Int32 when e.TryGetInt32(out int v):
                System.Buffers.Binary.BinaryPrimitives.WriteInt32LittleEndian(s, v);
                return true;
            case ValueKind.Int64 when e.TryGetInt64(out long v):
                System.Buffers.Binary.BinaryPrimitives.WriteInt64LittleEndian(s, v);
                return true;
            default:
                return false;
        }
    }

    // NaN and ±Inf reach the bridge as null (rosbridge's JSON); a number beyond double (1e999) is an infinity, as Python reads it.
    private static double ToDouble(JsonElement e) =>
        e.ValueKind == JsonValueKind.Null ? double.NaN
        : e.TryGetDouble(out double d) ? d
        : double.Parse(JsonMarshal.GetRawUtf8Value(e), System.Globalization.NumberStyles.Float, System.Globalization.CultureInfo.InvariantCulture);

    private static void WriteValue(CborOutput output, JsonElement value)
    {
        switch (value.ValueKind)
        {
            case JsonValueKind.Object:
                output.WriteMapHeader(CountProperties(value));
                foreach (JsonProperty property in value.EnumerateObject())
                {
                    output.WriteText(property.Name);
                    WriteValue(output, property.Value);
                }

                break;
            case JsonValueKind.Array:
                output.WriteArrayHeader(value.GetArrayLength());
                foreach (JsonElement item in value.EnumerateArray())
                {
                    WriteValue(output, item);
                }

                break;
            case JsonValueKind.String:
                ReadOnlySpan<byte> raw = JsonMarshal.GetRawUtf8Value(value);
                if (raw.IndexOf((byte)'\\') < 0)
                {
                    // Unescaped JSON text is the string's UTF-8 as it stands.
                    output.WriteText(raw.Slice(1, raw.Length - 2));
                }
                else
                {
                    output.WriteText(value.GetString()!);
                }

                break;
            case JsonValueKind.Number:
                if (value.TryGetInt64(out long signed))
                {
                    output.WriteInt64(signed);
                }
                else if (value.TryGetUInt64(out ulong unsigned))
                {
                    output.WriteUInt64(unsigned);
                }
                else
                {
                    output.WriteDouble(ToDouble(value));
                }

                break;
            case JsonValueKind.True:
                output.WriteBoolean(true);
                break;
            case JsonValueKind.False:
                output.WriteBoolean(false);
                break;
            default:
                output.WriteNull();
                break;
        }
    }

    private static int CountProperties(JsonElement obj)
    {
        int count = 0;
        foreach (JsonProperty unused in obj.EnumerateObject())
        {
            count++;
        }

        return count;
    }
}

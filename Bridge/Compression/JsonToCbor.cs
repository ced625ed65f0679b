namespace RosSharp.Bridge.Compression;

using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.Formats.Cbor;
using System.Text.Json;

/// <summary>
/// Writes a <c>publish</c> as rosbridge's <c>compression: "cbor"</c> does
/// (<c>internal/cbor_conversion.py</c>, <c>outgoing_message.py</c>): one CBOR map
/// <c>{op, topic, msg}</c>. The bridge has the message only as JSON, so values are encoded from
/// their JSON kind — integers as CBOR integers, other numbers as 64-bit floats, strings, booleans,
/// maps, arrays, <c>null</c> — except the fields <see cref="KnownFieldTypes"/> lists, which get
/// rosbridge's byte strings and little-endian RFC 8746 typed arrays.
/// </summary>
internal static class JsonToCbor
{
    /// <summary>The CBOR frame of a publish of <paramref name="msg"/> (of ROS type <paramref name="type"/>, if known) on <paramref name="topic"/>.</summary>
    public static byte[] Publish(string topic, JsonElement msg, string? type)
    {
        var writer = new CborWriter(CborConformanceMode.Lax, convertIndefiniteLengthEncodings: false);
        writer.WriteStartMap(3);
        writer.WriteTextString("op");
        writer.WriteTextString("publish");
        writer.WriteTextString("topic");
        writer.WriteTextString(topic);
        writer.WriteTextString("msg");
        WriteMessage(writer, msg, KnownFieldTypes.Of(type));
        writer.WriteEndMap();
        return writer.Encode();
    }

    /// <summary>The CBOR frame of a cbor-raw publish: <c>msg</c> is <c>{secs, nsecs, bytes}</c>, as rosbridge writes it.</summary>
    public static byte[] RawPublish(string topic, byte[] serialized, DateTimeOffset now)
    {
        long ticks = now.UtcTicks - DateTimeOffset.UnixEpoch.UtcTicks;
        var writer = new CborWriter(CborConformanceMode.Lax, convertIndefiniteLengthEncodings: false);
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

    private static void WriteMessage(CborWriter writer, JsonElement msg, IReadOnlyDictionary<string, ArrayEncoding>? fields)
    {
        if (fields is null || msg.ValueKind != JsonValueKind.Object)
        {
            WriteValue(writer, msg);
            return;
        }

        writer.WriteStartMap(CountProperties(msg));
        foreach (JsonProperty property in msg.EnumerateObject())
        {
            writer.WriteTextString(property.Name);
            if (!fields.TryGetValue(property.Name, out ArrayEncoding encoding) || !TryWriteArray(writer, property.Value, encoding))
            {
                WriteValue(writer, property.Value);
            }
        }

        writer.WriteEndMap();
    }

    private static void WriteValue(CborWriter writer, JsonElement value)
    {
        switch (value.ValueKind)
        {
            case JsonValueKind.Object:
                writer.WriteStartMap(CountProperties(value));
                foreach (JsonProperty property in value.EnumerateObject())
                {
                    writer.WriteTextString(property.Name);
                    WriteValue(writer, property.Value);
                }

                writer.WriteEndMap();
                break;
            case JsonValueKind.Array:
                writer.WriteStartArray(value.GetArrayLength());
                foreach (JsonElement item in value.EnumerateArray())
                {
                    WriteValue(writer, item);
                }

                writer.WriteEndArray();
                break;
            case JsonValueKind.String:
                writer.WriteTextString(value.GetString()!);
                break;
            case JsonValueKind.Number:
                if (value.TryGetInt64(out long signed))
                {
                    writer.WriteInt64(signed);
                }
                else if (value.TryGetUInt64(out ulong unsigned))
                {
                    writer.WriteUInt64(unsigned);
                }
                else
                {
                    writer.WriteDouble(value.GetDouble());
                }

                break;
            case JsonValueKind.True:
                writer.WriteBoolean(true);
                break;
            case JsonValueKind.False:
                writer.WriteBoolean(false);
                break;
            default:
                writer.WriteNull();
                break;
        }
    }

    /// <summary>Writes a known array field in rosbridge's binary form; <c>false</c> (nothing written) when the JSON does not fit it.</summary>
    private static bool TryWriteArray(CborWriter writer, JsonElement value, ArrayEncoding encoding)
    {
        // rosbridge's JSON carries uint8[] as base64; some clients send a list of numbers.
        if (encoding == ArrayEncoding.Bytes && value.ValueKind == JsonValueKind.String)
        {
            if (!value.TryGetBytesFromBase64(out byte[]? decoded))
            {
                return false;
            }

            writer.WriteByteString(decoded);
            return true;
        }

        if (value.ValueKind != JsonValueKind.Array)
        {
            return false;
        }

        (ulong tag, int size) = encoding switch
        {
            ArrayEncoding.Bytes => (0UL, 1),
            ArrayEncoding.Int8 => (72UL, 1),
            ArrayEncoding.UInt16 => (69UL, 2),
            ArrayEncoding.UInt32 => (70UL, 4),
            ArrayEncoding.UInt64 => (71UL, 8),
            ArrayEncoding.Int16 => (77UL, 2),
            ArrayEncoding.Int32 => (78UL, 4),
            ArrayEncoding.Int64 => (79UL, 8),
            ArrayEncoding.Float32 => (85UL, 4),
            _ => (86UL, 8),
        };
        var packed = new byte[value.GetArrayLength() * size];
        int offset = 0;
        foreach (JsonElement item in value.EnumerateArray())
        {
            if (!TryPut(item, encoding, packed.AsSpan(offset, size)))
            {
                return false;
            }

            offset += size;
        }

        if (encoding != ArrayEncoding.Bytes)
        {
            writer.WriteTag((CborTag)tag);
        }

        writer.WriteByteString(packed);
        return true;
    }

    private static bool TryPut(JsonElement e, ArrayEncoding encoding, Span<byte> s)
    {
        if (encoding is ArrayEncoding.Float32 or ArrayEncoding.Float64)
        {
            // NaN and ±Inf reach the bridge as null (rosbridge's JSON); in a typed array they are NaN again.
            double d = double.NaN;
            if (e.ValueKind != JsonValueKind.Null && (e.ValueKind != JsonValueKind.Number || !e.TryGetDouble(out d)))
            {
                return false;
            }

            if (encoding == ArrayEncoding.Float32)
            {
                BinaryPrimitives.WriteInt32LittleEndian(s, BitConverter.SingleToInt32Bits((float)d));
            }
            else
            {
                BinaryPrimitives.WriteInt64LittleEndian(s, BitConverter.DoubleToInt64Bits(d));
            }

            return true;
        }

        if (e.ValueKind != JsonValueKind.Number)
        {
            return false;
        }

        switch (encoding)
        {
            case ArrayEncoding.Bytes when e.TryGetByte(out byte v):
                s[0] = v;
                return true;
            case ArrayEncoding.Int8 when e.TryGetSByte(out sbyte v):
                s[0] = (byte)v;
                return true;
            case ArrayEncoding.UInt16 when e.TryGetUInt16(out ushort v):
                BinaryPrimitives.WriteUInt16LittleEndian(s, v);
                return true;
            case ArrayEncoding.UInt32 when e.TryGetUInt32(out uint v):
                BinaryPrimitives.WriteUInt32LittleEndian(s, v);
                return true;
            case ArrayEncoding.UInt64 when e.TryGetUInt64(out ulong v):
                BinaryPrimitives.WriteUInt64LittleEndian(s, v);
                return true;
            case ArrayEncoding.Int16 when e.TryGetInt16(out short v):
                BinaryPrimitives.WriteInt16LittleEndian(s, v);
                return true;
            case ArrayEncoding.Int32 when e.TryGetInt32(out int v):
                BinaryPrimitives.WriteInt32LittleEndian(s, v);
                return true;
            case ArrayEncoding.Int64 when e.TryGetInt64(out long v):
                BinaryPrimitives.WriteInt64LittleEndian(s, v);
                return true;
            default:
                return false;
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

namespace RosSharp.Bridge.Compression;

using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.Text;
using System.Text.Json;

/// <summary>
/// ROS 1 serialization (little-endian; a string is its <c>uint32</c> byte length and its UTF-8
/// bytes) of the few types whose layout the bridge knows without type definitions: the
/// single-field <c>std_msgs</c> types and <c>std_msgs/Empty</c>. cbor-raw needs these bytes; for
/// any other type the bridge refuses cbor-raw rather than send bytes it cannot vouch for.
/// </summary>
/// <remarks>
/// Only the ROS 1 form of a name (<c>std_msgs/String</c>) qualifies, as the library's message
/// classes use it: a ROS 2 bridge sends CDR, whose bytes differ, so <c>std_msgs/msg/String</c> is
/// refused too.
/// </remarks>
internal static class Ros1Serializer
{
    private static readonly Dictionary<string, string> DataFieldTypes = new(StringComparer.Ordinal)
    {
        ["std_msgs/String"] = "string",
        ["std_msgs/Bool"] = "bool",
        ["std_msgs/Byte"] = "int8",
        ["std_msgs/Char"] = "uint8",
        ["std_msgs/Int8"] = "int8",
        ["std_msgs/UInt8"] = "uint8",
        ["std_msgs/Int16"] = "int16",
        ["std_msgs/UInt16"] = "uint16",
        ["std_msgs/Int32"] = "int32",
        ["std_msgs/UInt32"] = "uint32",
        ["std_msgs/Int64"] = "int64",
        ["std_msgs/UInt64"] = "uint64",
        ["std_msgs/Float32"] = "float32",
        ["std_msgs/Float64"] = "float64",
        ["std_msgs/Empty"] = "",
    };

    /// <summary>Whether the bridge can serialize <paramref name="type"/>.</summary>
    public static bool Knows(string type) => DataFieldTypes.ContainsKey(type.Trim());

    /// <summary>The ROS 1 bytes of <paramref name="msg"/>, or <c>null</c> with <paramref name="error"/> when the JSON does not fit the type.</summary>
    public static byte[]? Serialize(string type, JsonElement msg, out string? error)
    {
        error = null;
        if (!DataFieldTypes.TryGetValue(type.Trim(), out string? field))
        {
            error = $"the bridge cannot serialize {type}";
            return null;
        }

        if (msg.ValueKind != JsonValueKind.Object)
        {
            error = $"a {type} is a JSON object";
            return null;
        }

        JsonElement data = default;
        bool present = false;
        foreach (JsonProperty property in msg.EnumerateObject())
        {
            if (field.Length == 0 || property.Name != "data")
            {
                error = $"{type} has no field '{property.Name}'";
                return null;
            }

            data = property.Value;
            present = true;
        }

        if (field.Length == 0)
        {
            return Array.Empty<byte>();
        }

        // A missing field takes its default, as rosbridge fills it.
        byte[]? bytes = present ? Primitive(field, data) : Primitive(field, default);
        if (bytes is null)
        {
            error = $"the 'data' of a {type} is a {field}, not {data.ValueKind}";
        }

        return bytes;
    }

    private static byte[]? Primitive(string field, JsonElement value)
    {
        bool missing = value.ValueKind == JsonValueKind.Undefined;
        bool number = value.ValueKind == JsonValueKind.Number;
        switch (field)
        {
            case "string":
                if (!missing && value.ValueKind != JsonValueKind.String)
                {
                    return null;
                }

                byte[] utf8 = Encoding.UTF8.GetBytes(missing ? "" : value.GetString()!);
                var bytes = new byte[4 + utf8.Length];
                BinaryPrimitives.WriteUInt32LittleEndian(bytes, (uint)utf8.Length);
                utf8.CopyTo(bytes, 4);
                return bytes;
            case "bool":
                return missing ? new byte[1] : value.ValueKind switch
                {
                    JsonValueKind.True => new byte[] { 1 },
                    JsonValueKind.False => new byte[] { 0 },
                    _ => null,
                };
            case "float32":
            case "float64":
                double d = 0;
                if (value.ValueKind == JsonValueKind.Null)
                {
                    d = double.NaN; // rosbridge's JSON for NaN and ±Inf
                }
                else if (!missing && (!number || !value.TryGetDouble(out d)))
                {
                    return null;
                }

                var f = new byte[field == "float32" ? 4 : 8];
                if (f.Length == 4)
                {
                    BinaryPrimitives.WriteInt32LittleEndian(f, BitConverter.SingleToInt32Bits((float)d));
                }
                else
                {
                    BinaryPrimitives.WriteInt64LittleEndian(f, BitConverter.DoubleToInt64Bits(d));
                }

                return f;
            default:
                if (!missing && !number)
                {
                    return null;
                }

                return Integer(field, value, missing);
        }
    }

    private static byte[]? Integer(string field, JsonElement value, bool missing)
    {
        var bytes = new byte[field switch { "int8" or "uint8" => 1, "int16" or "uint16" => 2, "int32" or "uint32" => 4, _ => 8 }];
        if (missing)
        {
            return bytes;
        }

        int bits = bytes.Length * 8;
        Span<byte> wide = stackalloc byte[8];
        if (field.StartsWith('u'))
        {
            if (!value.TryGetUInt64(out ulong u) || (bits < 64 && u >> bits != 0))
            {
                return null;
            }

            BinaryPrimitives.WriteUInt64LittleEndian(wide, u);
        }
        else
        {
            if (!value.TryGetInt64(out long s) || (bits < 64 && (s < -(1L << (bits - 1)) || s >= 1L << (bits - 1))))
            {
                return null;
            }

            BinaryPrimitives.WriteInt64LittleEndian(wide, s);
        }

        // Little-endian: the low bytes of the 64-bit value are the narrower value.
        wide.Slice(0, bytes.Length).CopyTo(bytes);
        return bytes;
    }
}

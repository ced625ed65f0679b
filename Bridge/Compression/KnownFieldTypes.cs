namespace RosSharp.Bridge.Compression;

using System;
using System.Collections.Generic;

/// <summary>
/// The array fields whose ROS type the bridge knows, by message type (either name form). The bridge
/// relays JSON without type definitions, and JSON cannot tell a base64 <c>uint8[]</c> from a string
/// or a <c>float32[]</c> from a <c>float64[]</c>; only for these fields does a CBOR frame get
/// rosbridge's byte strings and typed arrays, everything else is encoded from its JSON kind.
/// </summary>
/// <remarks>
/// The hook for type definitions: once the bridge learns message layouts, it fills this table
/// (nested fields included) instead of the hand-written entries. Until then it lists the types
/// whose bulk is one top-level array, where the saving is.
/// </remarks>
internal static class KnownFieldTypes
{
    private static readonly Dictionary<string, IReadOnlyDictionary<string, ArrayEncoding>> Table = new(StringComparer.Ordinal)
    {
        ["sensor_msgs/Image"] = Fields(("data", ArrayEncoding.Bytes)),
        ["sensor_msgs/CompressedImage"] = Fields(("data", ArrayEncoding.Bytes)),
        ["sensor_msgs/PointCloud2"] = Fields(("data", ArrayEncoding.Bytes)),
        ["sensor_msgs/LaserScan"] = Fields(("ranges", ArrayEncoding.Float32), ("intensities", ArrayEncoding.Float32)),
        ["std_msgs/ByteMultiArray"] = Fields(("data", ArrayEncoding.Int8)),
        ["std_msgs/UInt8MultiArray"] = Fields(("data", ArrayEncoding.Bytes)),
        ["std_msgs/Int16MultiArray"] = Fields(("data", ArrayEncoding.Int16)),
        ["std_msgs/UInt16MultiArray"] = Fields(("data", ArrayEncoding.UInt16)),
        ["std_msgs/Int32MultiArray"] = Fields(("data", ArrayEncoding.Int32)),
        ["std_msgs/UInt32MultiArray"] = Fields(("data", ArrayEncoding.UInt32)),
        ["std_msgs/Int64MultiArray"] = Fields(("data", ArrayEncoding.Int64)),
        ["std_msgs/UInt64MultiArray"] = Fields(("data", ArrayEncoding.UInt64)),
        ["std_msgs/Float32MultiArray"] = Fields(("data", ArrayEncoding.Float32)),
        ["std_msgs/Float64MultiArray"] = Fields(("data", ArrayEncoding.Float64)),
    };

    /// <summary>The known array fields of <paramref name="type"/>'s top level, or <c>null</c>.</summary>
    public static IReadOnlyDictionary<string, ArrayEncoding>? Of(string? type) =>
        type is not null && Table.TryGetValue(RosTypeName.Canonical(type), out IReadOnlyDictionary<string, ArrayEncoding>? fields) ? fields : null;

    private static IReadOnlyDictionary<string, ArrayEncoding> Fields(params (string Name, ArrayEncoding Encoding)[] fields)
    {
        var map = new Dictionary<string, ArrayEncoding>(StringComparer.Ordinal);
        foreach ((string name, ArrayEncoding encoding) in fields)
        {
            map[name] = encoding;
        }

        return map;
    }
}

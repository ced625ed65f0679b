namespace RosSharp.Bridge.Compression;

/// <summary>How a CBOR frame carries an array field whose ROS type the bridge knows (rosbridge's <c>cbor_conversion.py</c>).</summary>
internal enum ArrayEncoding
{
    /// <summary><c>uint8[]</c> / <c>char[]</c>: a byte string (base64 in JSON).</summary>
    Bytes,

    /// <summary><c>int8[]</c>: typed array tag 72.</summary>
    Int8,

    /// <summary><c>uint16[]</c>: tag 69 (little-endian).</summary>
    UInt16,

    /// <summary><c>uint32[]</c>: tag 70.</summary>
    UInt32,

    /// <summary><c>uint64[]</c>: tag 71.</summary>
    UInt64,

    /// <summary><c>int16[]</c>: tag 77.</summary>
    Int16,

    /// <summary><c>int32[]</c>: tag 78.</summary>
    Int32,

    /// <summary><c>int64[]</c>: tag 79.</summary>
    Int64,

    /// <summary><c>float32[]</c>: tag 85.</summary>
    Float32,

    /// <summary><c>float64[]</c>: tag 86.</summary>
    Float64,
}

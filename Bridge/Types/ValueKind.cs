namespace RosSharp.Bridge.Types;

/// <summary>What one value (a field, or one element of an array field) must be in JSON.</summary>
internal enum ValueKind
{
    Bool,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Float32,
    Float64,
    String,

    /// <summary>ROS 1 <c>time</c>: <c>{secs, nsecs}</c>, both uint32, or <c>"now"</c>.</summary>
    Ros1Time,

    /// <summary>ROS 1 <c>duration</c>: <c>{secs, nsecs}</c>, both int32.</summary>
    Ros1Duration,

    /// <summary><c>builtin_interfaces/Time</c>: <c>{sec, nanosec}</c> (rosbridge also reads <c>secs</c>, <c>nsecs</c>), or <c>"now"</c>.</summary>
    Ros2Time,

    /// <summary><c>builtin_interfaces/Duration</c>: as <see cref="Ros2Time"/>, without <c>"now"</c>.</summary>
    Ros2Duration,

    /// <summary>A nested message: a JSON object.</summary>
    Message,
}

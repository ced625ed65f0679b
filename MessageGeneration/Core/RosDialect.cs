namespace RosSharp.MessageGeneration;

/// <summary>Which ROS a definition is written for: the two differ in primitives, names and syntax.</summary>
public enum RosDialect
{
    /// <summary>ROS 1 (genmsg): <c>time</c>, <c>duration</c>, <c>Header</c> shorthand, type names <c>pkg/Name</c>.</summary>
    Ros1,

    /// <summary>ROS 2 (rosidl): <c>wstring</c>, bounded arrays and strings, default values, type names <c>pkg/msg/Name</c>.</summary>
    Ros2,
}

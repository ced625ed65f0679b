namespace RosSharp.Bridge.Types;

using System;
using System.Collections.Generic;
using RosSharp.MessageGeneration;

/// <summary>
/// A message type compiled from its definition for checking JSON against it: the fields in
/// definition order, each with its type and the JSON of its default, and a name → index map.
/// </summary>
internal sealed class MessageShape
{
    private FieldShape[] fields = System.Array.Empty<FieldShape>();
    private Dictionary<string, int> index = new(StringComparer.Ordinal);

    public MessageShape(string typeName, RosDialect dialect)
    {
        TypeName = typeName;
        Dialect = dialect;
        // rosbridge stamps every std_msgs/Header it fills from JSON with the current time first.
        IsHeader = RosTypeName.AreSame(typeName, "std_msgs/Header");

        // rosbridge's ROS 2 branch reads builtin_interfaces' Time and Duration as times even as
        // a whole message: "now", and secs/nsecs for sec/nanosec.
        if (dialect == RosDialect.Ros2)
        {
            AsTime = RosTypeName.AreSame(typeName, "builtin_interfaces/Time") ? new ValueShape(ValueKind.Ros2Time, "builtin_interfaces/Time")
                : RosTypeName.AreSame(typeName, "builtin_interfaces/Duration") ? new ValueShape(ValueKind.Ros2Duration, "builtin_interfaces/Duration")
                : null;
        }
    }

    /// <summary>The type's name in its dialect's form (<c>geometry_msgs/Twist</c>, <c>geometry_msgs/msg/Twist</c>).</summary>
    public string TypeName { get; }

    public RosDialect Dialect { get; }

    public bool IsHeader { get; }

    /// <summary>For ROS 2's <c>builtin_interfaces/Time</c> and <c>Duration</c>: the time a whole message of it is read as.</summary>
    public ValueShape? AsTime { get; }

    public IReadOnlyList<FieldShape> Fields => fields;

    /// <summary>The JSON of the whole message with every field at its default.</summary>
    public byte[] DefaultJson { get; private set; } = System.Array.Empty<byte>();

    /// <summary>Sets the fields once they are compiled (nested shapes first).</summary>
    public void Complete(FieldShape[] compiled, byte[] defaultJson)
    {
        var map = new Dictionary<string, int>(compiled.Length, StringComparer.Ordinal);
        for (int i = 0; i < compiled.Length; i++)
        {
            map[compiled[i].Name] = i;
        }

        fields = compiled;
        index = map;
        DefaultJson = defaultJson;
    }

    public bool TryGetField(string name, out int field) => index.TryGetValue(name, out field);
}

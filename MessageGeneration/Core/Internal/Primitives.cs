namespace RosSharp.MessageGeneration.Internal;

using System.Collections.Generic;

/// <summary>The primitive types of each dialect and the C# type ROS# gives each.</summary>
internal static class Primitives
{
    // ROS# maps byte and char the same in both dialects (byte: int8's deprecated alias, sbyte;
    // char: uint8's, byte), and so do we, so ROS# code compiles against what we generate.
    private static readonly Dictionary<string, string> Common = new()
    {
        ["bool"] = "bool",
        ["int8"] = "sbyte",
        ["uint8"] = "byte",
        ["int16"] = "short",
        ["uint16"] = "ushort",
        ["int32"] = "int",
        ["uint32"] = "uint",
        ["int64"] = "long",
        ["uint64"] = "ulong",
        ["float32"] = "float",
        ["float64"] = "double",
        ["string"] = "string",
        ["byte"] = "sbyte",
        ["char"] = "byte",
    };

    /// <summary>ROS 1's own: <c>time</c> and <c>duration</c>, which are messages of std_msgs in C#.</summary>
    public static readonly HashSet<string> Ros1Only = new() { "time", "duration" };

    /// <summary>ROS 2's own.</summary>
    public static readonly HashSet<string> Ros2Only = new() { "wstring" };

    /// <summary>Whether <paramref name="name"/> is a primitive of <paramref name="dialect"/>.</summary>
    public static bool IsPrimitive(string name, RosDialect dialect) =>
        Common.ContainsKey(name) || (dialect == RosDialect.Ros1 ? Ros1Only : Ros2Only).Contains(name);

    /// <summary>Whether <paramref name="name"/> is a primitive of the other dialect only.</summary>
    public static bool IsPrimitiveOfOtherDialect(string name, RosDialect dialect) =>
        (dialect == RosDialect.Ros1 ? Ros2Only : Ros1Only).Contains(name);

    /// <summary>The C# keyword type of a primitive other than <c>time</c> and <c>duration</c>.</summary>
    public static string CSharpType(string name) => name == "wstring" ? "string" : Common[name];

    /// <summary>Whether the primitive is a string (<c>string</c> or <c>wstring</c>).</summary>
    public static bool IsString(string name) => name == "string" || name == "wstring";

    /// <summary>Whether the primitive is ROS 1's <c>time</c> or <c>duration</c>.</summary>
    public static bool IsTime(string name) => Ros1Only.Contains(name);
}

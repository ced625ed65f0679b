namespace RosSharp.MessageGeneration;

/// <summary>Whether a field holds one value or an array, and which kind of array.</summary>
public enum ArrayKind
{
    /// <summary>One value.</summary>
    None,

    /// <summary><c>T[]</c>: any length.</summary>
    Unbounded,

    /// <summary><c>T[&lt;=N]</c> (ROS 2): at most <see cref="FieldType.ArrayLength"/> elements.</summary>
    Bounded,

    /// <summary><c>T[N]</c>: exactly <see cref="FieldType.ArrayLength"/> elements.</summary>
    Fixed,
}

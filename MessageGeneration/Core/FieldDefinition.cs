namespace RosSharp.MessageGeneration;

/// <summary>One field of a message: <c>TYPE NAME</c>, in ROS 2 perhaps with a default value.</summary>
public sealed class FieldDefinition
{
    internal FieldDefinition(string name, FieldType type, object? defaultValue, string? comment, int line)
    {
        Name = name;
        Type = type;
        DefaultValue = defaultValue;
        Comment = comment;
        Line = line;
    }

    /// <summary>The field's name as defined (also its JSON name).</summary>
    public string Name { get; }

    /// <summary>The field's type.</summary>
    public FieldType Type { get; }

    /// <summary>
    /// The ROS 2 default value, or <c>null</c>: a <see cref="bool"/>, <see cref="long"/>, <see cref="ulong"/>,
    /// <see cref="double"/> or <see cref="string"/>, or for an array a read-only list of those.
    /// </summary>
    public object? DefaultValue { get; }

    /// <summary>The comment lines just above the field and after it on its line, or <c>null</c>.</summary>
    public string? Comment { get; }

    /// <summary>The 1-based line of the definition file.</summary>
    public int Line { get; }
}

namespace RosSharp.MessageGeneration;

/// <summary>A constant of a message: <c>TYPE NAME=VALUE</c>, always of a primitive type.</summary>
public sealed class ConstantDefinition
{
    internal ConstantDefinition(string name, FieldType type, object value, string? comment, int line)
    {
        Name = name;
        Type = type;
        Value = value;
        Comment = comment;
        Line = line;
    }

    /// <summary>The constant's name as defined.</summary>
    public string Name { get; }

    /// <summary>The constant's primitive type.</summary>
    public FieldType Type { get; }

    /// <summary>The value: a <see cref="bool"/>, <see cref="long"/>, <see cref="ulong"/>, <see cref="double"/> or <see cref="string"/>.</summary>
    public object Value { get; }

    /// <summary>The comment lines just above the constant and after it on its line, or <c>null</c>.</summary>
    public string? Comment { get; }

    /// <summary>The 1-based line of the definition file.</summary>
    public int Line { get; }
}

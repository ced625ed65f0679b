namespace RosSharp.MessageGeneration;

using System.Globalization;

/// <summary>The type of a field or constant: a primitive or a message, perhaps an array of them.</summary>
public sealed class FieldType
{
    internal FieldType(string? package, string name, int? stringBound, ArrayKind array, int? arrayLength)
    {
        Package = package;
        Name = name;
        StringBound = stringBound;
        Array = array;
        ArrayLength = arrayLength;
    }

    /// <summary>The package of a message type (resolved: <c>Header</c> in ROS 1 is <c>std_msgs</c>); <c>null</c> for a primitive.</summary>
    public string? Package { get; }

    /// <summary>The primitive's name as written (<c>int32</c>, <c>string</c>, <c>time</c>) or the message's name (<c>Point</c>).</summary>
    public string Name { get; }

    /// <summary>Whether this is a primitive rather than a message.</summary>
    public bool IsPrimitive => Package is null;

    /// <summary>The longest a bounded string may be (<c>string&lt;=10</c>), or <c>null</c>.</summary>
    public int? StringBound { get; }

    /// <summary>Whether the field is an array, and which kind.</summary>
    public ArrayKind Array { get; }

    /// <summary>The length of a fixed array or the bound of a bounded one; <c>null</c> otherwise.</summary>
    public int? ArrayLength { get; }

    /// <summary>The same type without its array part: the type of one element.</summary>
    public FieldType Element => Array == ArrayKind.None ? this : new FieldType(Package, Name, StringBound, ArrayKind.None, null);

    /// <summary>The type as a definition spells it, with the package resolved (<c>geometry_msgs/Point[3]</c>).</summary>
    public override string ToString()
    {
        string text = Package is null ? Name : Package + "/" + Name;
        if (StringBound is int bound)
        {
            text += "<=" + bound.ToString(CultureInfo.InvariantCulture);
        }

        return Array switch
        {
            ArrayKind.Unbounded => text + "[]",
            ArrayKind.Bounded => text + "[<=" + ArrayLength!.Value.ToString(CultureInfo.InvariantCulture) + "]",
            ArrayKind.Fixed => text + "[" + ArrayLength!.Value.ToString(CultureInfo.InvariantCulture) + "]",
            _ => text,
        };
    }
}

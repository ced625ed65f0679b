namespace RosSharp.Bridge.Types;

/// <summary>The type of one value: a primitive, a time, or a message with its own shape.</summary>
internal sealed class ValueShape
{
    public ValueShape(ValueKind kind, string rosName, int? stringBound = null, MessageShape? message = null)
    {
        Kind = kind;
        RosName = rosName;
        StringBound = stringBound;
        Message = message;
    }

    public ValueKind Kind { get; }

    /// <summary>The type as a definition writes it (<c>int32</c>, <c>time</c>, <c>geometry_msgs/Point</c>), for refusals.</summary>
    public string RosName { get; }

    /// <summary>The longest a ROS 2 bounded string may be, in characters.</summary>
    public int? StringBound { get; }

    /// <summary>The nested message's shape when <see cref="Kind"/> is <see cref="ValueKind.Message"/>.</summary>
    public MessageShape? Message { get; }
}

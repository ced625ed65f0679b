namespace RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// One JSON value inside a received message (a <c>msg</c>, <c>args</c> or <c>values</c> field),
/// kept unparsed into a type until the consumer that knows the type asks for it — off the
/// receive loop.
/// </summary>
public abstract class MessagePayload
{
    /// <summary>The JSON kind of this value.</summary>
    public abstract FieldKind Kind { get; }

    /// <summary>Converts the value to <typeparamref name="T"/>.</summary>
    /// <exception cref="RosSerializationException">The JSON does not fit <typeparamref name="T"/>.</exception>
    public abstract T Deserialize<T>();

    /// <summary>The value as compact JSON text, exactly as a relay would forward it.</summary>
    public abstract string GetRawText();

    /// <summary>The value when it is a JSON string (rosbridge sends error texts this way); otherwise <c>null</c>.</summary>
    public abstract string? AsString();

    /// <summary>Holds the message this value is part of, as <see cref="IncomingMessage.Retain"/> does: for a reader off the receive loop.</summary>
    internal virtual void Retain()
    {
    }

    /// <summary>Gives back a hold taken with <see cref="Retain"/>; the value may not be read afterwards.</summary>
    internal virtual void Release()
    {
    }
}

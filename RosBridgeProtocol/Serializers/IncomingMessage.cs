namespace RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// A received rosbridge envelope, parsed once. Scalar fields are read directly; nested values
/// (<c>msg</c>, <c>args</c>, <c>values</c>) come as <see cref="MessagePayload"/>s that are
/// converted to a type only by the consumer that knows it.
/// </summary>
public abstract class IncomingMessage
{
    /// <summary>The <c>op</c> field, or <c>null</c> when it is missing or not a string.</summary>
    public string? Op => GetString("op");

    /// <summary>The <c>id</c> field, or <c>null</c> when it is missing or not a string.</summary>
    public string? Id => GetString("id");

    /// <summary>The JSON kind of <paramref name="field"/>.</summary>
    public abstract FieldKind KindOf(string field);

    /// <summary>The field's value if it is a string, else <c>null</c>.</summary>
    public abstract string? GetString(string field);

    /// <summary>The field's value if it is a boolean, else <c>null</c>.</summary>
    public abstract bool? GetBoolean(string field);

    /// <summary>The field's value if it is an integer literal (no fraction, no exponent) that fits <see cref="long"/>, else <c>null</c>.</summary>
    public abstract long? GetInt64(string field);

    /// <summary>The field's value if it is a number, else <c>null</c>.</summary>
    public abstract double? GetDouble(string field);

    /// <summary>The field as an unconverted payload, or <c>null</c> when it is missing.</summary>
    public abstract MessagePayload? GetPayload(string field);

    /// <summary>The whole envelope as compact JSON text.</summary>
    public abstract string GetRawText();

    /// <summary>
    /// The field's value as the UTF-8 bytes of its text if it is a string, else <c>null</c>: a
    /// <c>fragment</c>'s <c>data</c>, joined with its series as bytes. A lone surrogate, which
    /// UTF-8 cannot carry, becomes U+FFFD (as Newtonsoft.Json reads an escaped one already).
    /// </summary>
    internal virtual byte[]? GetUtf8Slice(string field) =>
        GetString(field) is { } text ? System.Text.Encoding.UTF8.GetBytes(text) : null;

    /// <summary>
    /// Takes one more hold on what this message and its payloads read from, for a reader that
    /// reads it later, off the receive loop; each hold is given back with one <see cref="Release"/>.
    /// Nothing to hold unless the parse rented pooled memory (System.Text.Json's document).
    /// </summary>
    internal virtual void Retain()
    {
    }

    /// <summary>
    /// Gives one hold back; the last (the parser's own, then every <see cref="Retain"/>'s) returns
    /// the pooled memory, after which nothing of the message may be read. A hold never given back
    /// costs only the pooling: the garbage collector takes the memory instead.
    /// </summary>
    internal virtual void Release()
    {
    }
}

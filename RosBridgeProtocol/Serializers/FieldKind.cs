namespace RosSharp.RosBridgeClient.Serializers;

/// <summary>The JSON kind of one field of a received message, so callers can refuse mistyped fields.</summary>
public enum FieldKind
{
    /// <summary>The field is not present.</summary>
    Missing,

    /// <summary>The field is JSON <c>null</c>.</summary>
    Null,

    /// <summary>A JSON string.</summary>
    String,

    /// <summary>A JSON number.</summary>
    Number,

    /// <summary>JSON <c>true</c> or <c>false</c>.</summary>
    Boolean,

    /// <summary>A JSON object.</summary>
    Object,

    /// <summary>A JSON array.</summary>
    Array,
}

namespace RosSharp.Bridge.Compression;

/// <summary>
/// The <c>compression</c> of a <c>subscribe</c>, in rosbridge's order of precedence: when one
/// client subscribes to a topic several times, the strongest of its compressions applies to all
/// (rosbridge's <c>Subscription.update_params</c>: cbor-raw over cbor over png over none).
/// </summary>
internal enum TopicCompression
{
    /// <summary>JSON text.</summary>
    None,

    /// <summary>The JSON text packed into a PNG, in an op <c>png</c>.</summary>
    Png,

    /// <summary>The whole <c>publish</c> as CBOR, in a binary frame.</summary>
    Cbor,

    /// <summary>The ROS-serialized message in a CBOR <c>publish</c>, in a binary frame.</summary>
    CborRaw,
}

namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>subscribe</c> operation: asks the bridge for a topic's messages.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class Subscription
{
    /// <summary>The operation's name on the wire, <c>subscribe</c>.</summary>
    public string op => "subscribe";

    /// <summary>Names the subscription; <c>unsubscribe</c> repeats it.</summary>
    public string? id { get; set; }

    /// <summary>The topic.</summary>
    public string topic { get; set; } = "";

    /// <summary>The expected ROS message type name.</summary>
    public string? type { get; set; }

    /// <summary>The least time between two messages, in milliseconds (0: no limit).</summary>
    public int? throttle_rate { get; set; }

    /// <summary>How many messages the bridge holds when they come faster than it sends, dropping older ones (0: no limit).</summary>
    public int? queue_length { get; set; }

    /// <summary>The largest message the bridge sends unfragmented.</summary>
    public int? fragment_size { get; set; }

    /// <summary><c>none</c>, <c>png</c>, <c>cbor</c> or <c>cbor-raw</c>.</summary>
    public string? compression { get; set; }
}
#pragma warning restore CA1707, IDE1006

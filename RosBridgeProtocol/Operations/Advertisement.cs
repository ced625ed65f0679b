namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>advertise</c> operation: announces that this client will publish on a topic.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class Advertisement
{
    /// <summary>The operation's name on the wire, <c>advertise</c>.</summary>
    public string op => "advertise";

    /// <summary>Names this advertisement; <c>unadvertise</c> repeats it, as the bridge withdraws only the advertisement it names.</summary>
    public string? id { get; set; }

    /// <summary>The topic.</summary>
    public string topic { get; set; } = "";

    /// <summary>The ROS message type name.</summary>
    public string type { get; set; } = "";

    /// <summary>Whether the last message is kept for late subscribers.</summary>
    public bool? latch { get; set; }

    /// <summary>The queue of the ROS publisher the bridge creates (rosbridge's default, when absent: 100).</summary>
    public int? queue_size { get; set; }
}
#pragma warning restore CA1707, IDE1006

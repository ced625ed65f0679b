namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>unsubscribe</c> operation: ends a subscription.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class Unsubscription
{
    /// <summary>The operation's name on the wire, <c>unsubscribe</c>.</summary>
    public string op => "unsubscribe";

    /// <summary>The subscription's id; without it, every subscription of this client to the topic ends.</summary>
    public string? id { get; set; }

    /// <summary>The topic.</summary>
    public string topic { get; set; } = "";
}
#pragma warning restore CA1707, IDE1006

namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>publish</c> operation: a message on a topic.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class Publication
{
    /// <summary>The operation's name on the wire, <c>publish</c>.</summary>
    public string op => "publish";

    /// <summary>Names this publication.</summary>
    public string? id { get; set; }

    /// <summary>The topic.</summary>
    public string topic { get; set; } = "";

    /// <summary>The message.</summary>
    public object msg { get; set; } = null!;
}
#pragma warning restore CA1707, IDE1006

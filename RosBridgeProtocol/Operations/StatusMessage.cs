namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>status</c> operation: a report from the bridge about an earlier operation.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class StatusMessage
{
    /// <summary>The operation's name on the wire, <c>status</c>.</summary>
    public string op => "status";

    /// <summary>The id of the operation it concerns.</summary>
    public string? id { get; set; }

    /// <summary><c>info</c>, <c>warning</c>, <c>error</c> or <c>none</c>.</summary>
    public string level { get; set; } = "";

    /// <summary>The text.</summary>
    public string msg { get; set; } = "";
}
#pragma warning restore CA1707, IDE1006

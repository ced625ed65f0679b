namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>set_level</c> operation: chooses which status messages the bridge sends.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class SetLevel
{
    /// <summary>The operation's name on the wire, <c>set_level</c>.</summary>
    public string op => "set_level";

    /// <summary>Names this request.</summary>
    public string? id { get; set; }

    /// <summary><c>info</c>, <c>warning</c>, <c>error</c> or <c>none</c>.</summary>
    public string level { get; set; } = "";
}
#pragma warning restore CA1707, IDE1006

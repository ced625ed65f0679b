namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>unadvertise</c> operation: withdraws an advertisement.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class Unadvertisement
{
    /// <summary>The operation's name on the wire, <c>unadvertise</c>.</summary>
    public string op => "unadvertise";

    /// <summary>The advertisement's id.</summary>
    public string? id { get; set; }

    /// <summary>The topic.</summary>
    public string topic { get; set; } = "";
}
#pragma warning restore CA1707, IDE1006

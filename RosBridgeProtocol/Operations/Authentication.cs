namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>auth</c> operation: authenticates this connection (rosauth); must be the first message.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class Authentication
{
    /// <summary>The operation's name on the wire, <c>auth</c>.</summary>
    public string op => "auth";

    /// <summary>The message authentication code.</summary>
    public string mac { get; set; } = "";

    /// <summary>The client's address.</summary>
    public string client { get; set; } = "";

    /// <summary>The bridge's address.</summary>
    public string dest { get; set; } = "";

    /// <summary>A random text.</summary>
    public string rand { get; set; } = "";

    /// <summary>The time of the request.</summary>
    public AuthTime t { get; set; } = new();

    /// <summary>The user level.</summary>
    public string level { get; set; } = "";

    /// <summary>When the authentication expires.</summary>
    public AuthTime end { get; set; } = new();
}
#pragma warning restore CA1707, IDE1006

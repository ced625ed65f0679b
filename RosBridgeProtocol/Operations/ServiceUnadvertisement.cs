namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>unadvertise_service</c> operation: withdraws an offered service.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ServiceUnadvertisement
{
    /// <summary>The operation's name on the wire, <c>unadvertise_service</c>.</summary>
    public string op => "unadvertise_service";

    /// <summary>The service.</summary>
    public string service { get; set; } = "";
}
#pragma warning restore CA1707, IDE1006

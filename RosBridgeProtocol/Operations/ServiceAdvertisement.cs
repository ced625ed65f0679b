namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>advertise_service</c> operation: offers a service through the bridge.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ServiceAdvertisement
{
    /// <summary>The operation's name on the wire, <c>advertise_service</c>.</summary>
    public string op => "advertise_service";

    /// <summary>The ROS service type name.</summary>
    public string type { get; set; } = "";

    /// <summary>The service.</summary>
    public string service { get; set; } = "";
}
#pragma warning restore CA1707, IDE1006

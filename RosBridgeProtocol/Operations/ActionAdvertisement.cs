namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>advertise_action</c> operation: offers a ROS 2 action through the bridge.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ActionAdvertisement
{
    /// <summary>The operation's name on the wire, <c>advertise_action</c>.</summary>
    public string op => "advertise_action";

    /// <summary>The ROS 2 action type name.</summary>
    public string type { get; set; } = "";

    /// <summary>The action.</summary>
    public string action { get; set; } = "";
}
#pragma warning restore CA1707, IDE1006

namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>unadvertise_action</c> operation: withdraws an offered ROS 2 action.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ActionUnadvertisement
{
    /// <summary>The operation's name on the wire, <c>unadvertise_action</c>.</summary>
    public string op => "unadvertise_action";

    /// <summary>The action.</summary>
    public string action { get; set; } = "";
}
#pragma warning restore CA1707, IDE1006

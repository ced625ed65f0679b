namespace RosSharp.RosBridgeClient.MessageTypes.Rosapi;

using RosSharp.RosBridgeClient;

/// <summary>The response of rosapi's <c>/rosapi/action_servers</c> (<c>rosapi_msgs/srv/GetActionServers</c>).</summary>
public class GetActionServersResponse : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "rosapi_msgs/srv/GetActionServers";

    /// <summary>
    /// The fully qualified names of the actions rosapi sees in the ROS graph. Absent means no
    /// server; present means only that some node has the action open (a server, or a client).
    /// </summary>
    public string[] action_servers { get; set; } = System.Array.Empty<string>();
}

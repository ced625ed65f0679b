namespace RosSharp.RosBridgeClient.MessageTypes.Rosapi;

using RosSharp.RosBridgeClient;

/// <summary>The request of rosapi's <c>/rosapi/action_servers</c> (<c>rosapi_msgs/srv/GetActionServers</c>); it has no fields.</summary>
public class GetActionServersRequest : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "rosapi_msgs/srv/GetActionServers";
}

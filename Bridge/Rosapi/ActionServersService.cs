namespace RosSharp.Bridge.Rosapi;

using System;
using System.Linq;
using RosSharp.RosBridgeClient.Operations;

/// <summary>
/// The one rosapi service this bridge answers, <c>/rosapi/action_servers</c>
/// (<c>rosapi_msgs/srv/GetActionServers</c>: an empty request, a response
/// <c>{ "action_servers": string[] }</c>), so a client can ask whether an action has a server
/// before it sends a goal that the real ROS 2 bridge would never answer.
/// </summary>
/// <remarks>
/// The real rosapi node (a separate process the standard launch files start beside rosbridge)
/// lists every name with <c>&lt;name&gt;/_action/feedback</c> and <c>…/status</c> topics in the
/// ROS graph, fully qualified and sorted. That includes actions only a client has open, and an
/// action advertised through rosbridge stays listed after <c>unadvertise_action</c>, because
/// rosbridge never destroys its ActionServer. This bridge has no graph: it lists the actions its
/// clients advertise now, so a withdrawn action leaves the list at once.
/// </remarks>
internal sealed class ActionServersService
{
    /// <summary>The service's name, as rosapi offers it.</summary>
    public const string Name = "/rosapi/action_servers";

    private readonly ActionRouter actions;

    public ActionServersService(ActionRouter actions)
    {
        this.actions = actions;
    }

    /// <summary>Whether a call to <paramref name="service"/> is a call to this service (rosbridge resolves a relative name against the root).</summary>
    public static bool IsCalled(string service) => service == Name || service == Name[1..];

    /// <summary>Answers the call <paramref name="id"/> of <paramref name="client"/>; the request has no fields, so its arguments are not read.</summary>
    public void Call(BridgeConnection client, string service, string? id)
    {
        string[] names = actions.AdvertisedActions()
            .Select(name => name.StartsWith('/') ? name : "/" + name)
            .Distinct(StringComparer.Ordinal)
            .OrderBy(name => name, StringComparer.Ordinal)
            .ToArray();
        client.Send(new ServiceResponse { id = id, service = service, values = new { action_servers = names }, result = true });
    }
}

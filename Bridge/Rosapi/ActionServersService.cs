namespace RosSharp.Bridge.Rosapi;

using System;
using System.Collections.Generic;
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
/// lists names from the ROS graph, fully qualified and sorted: on ROS 2 every name with
/// <c>&lt;name&gt;/_action/feedback</c> and <c>…/status</c> topics, on ROS 1 (<c>rosapi/GetActionServers</c>,
/// the same shape) every namespace with all five actionlib topics <c>cancel</c>, <c>feedback</c>,
/// <c>goal</c>, <c>result</c> and <c>status</c> published or subscribed by anyone. Either way
/// that includes actions only a client has open, and on ROS 2 an action advertised through
/// rosbridge stays listed after <c>unadvertise_action</c>, because rosbridge never destroys its
/// ActionServer. This bridge has no graph: it lists the ROS 2 actions its clients advertise now
/// (a withdrawn action leaves the list at once) and the ROS 1 actions whose five topics its
/// clients advertise or subscribe to now, both in one list.
/// </remarks>
internal sealed class ActionServersService
{
    /// <summary>The service's name, as rosapi offers it.</summary>
    public const string Name = "/rosapi/action_servers";

    // actionlib's topics under an action's namespace, all of which ROS 1 rosapi requires.
    private static readonly string[] ActionlibTopics = { "cancel", "feedback", "goal", "result", "status" };

    private readonly ActionRouter actions;
    private readonly TopicRouter topics;

    public ActionServersService(ActionRouter actions, TopicRouter topics)
    {
        this.actions = actions;
        this.topics = topics;
    }

    /// <summary>Whether a call to <paramref name="service"/> is a call to this service (rosbridge resolves a relative name against the root).</summary>
    public static bool IsCalled(string service) => service == Name || service == Name[1..];

    /// <summary>Answers the call <paramref name="id"/> of <paramref name="client"/>; the request has no fields, so its arguments are not read.</summary>
    public void Call(BridgeConnection client, string service, string? id)
    {
        string[] names = actions.AdvertisedActions()
            .Concat(ActionlibNamespaces(topics.TopicNames()))
            .Select(name => name.StartsWith('/') ? name : "/" + name)
            .Distinct(StringComparer.Ordinal)
            .OrderBy(name => name, StringComparer.Ordinal)
            .ToArray();
        client.Send(new ServiceResponse { id = id, service = service, values = new { action_servers = names }, result = true });
    }

    private static IEnumerable<string> ActionlibNamespaces(string[] topicNames) =>
        topicNames
            .Select(topic => (Slash: topic.LastIndexOf('/'), Topic: topic))
            .Where(t => t.Slash > 0 && ActionlibTopics.Contains(t.Topic[(t.Slash + 1)..]))
            .GroupBy(t => t.Topic[..t.Slash], t => t.Topic[(t.Slash + 1)..], StringComparer.Ordinal)
            .Where(ns => ns.Distinct(StringComparer.Ordinal).Count() == ActionlibTopics.Length)
            .Select(ns => ns.Key);
}

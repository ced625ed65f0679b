namespace RosSharp.Bridge;

using System;
using System.Runtime.CompilerServices;

/// <summary>
/// Compares ROS type names the way rosbridge accepts them (<c>pkg/msg/Name</c> and <c>pkg/Name</c>
/// name the same type), and completes a client's short names in the shape of the dialect it speaks.
/// </summary>
/// <remarks>
/// rosbridge's ROS 2 server takes <c>std_msgs/String</c> and reports the type as ROS 2 names it,
/// <c>std_msgs/msg/String</c> (<c>srv</c> for services, <c>action</c> for actions); the ROS 1 server
/// keeps <c>std_msgs/String</c>. The protocol does not say which a client speaks, so this bridge takes
/// it from the names the client uses: a client is a ROS 2 client from the first type name it writes in
/// the ROS 2 form, or the first action operation it sends (actions through rosbridge are ROS 2's), and
/// its short names are completed from then on. A short name that only ROS 2 defines is completed
/// for any client. Everything else keeps the short form, as the ROS 1 server keeps it.
/// </remarks>
internal static class RosTypeName
{
    // Keyed by the connection object, so a closed connection's entry goes with it.
    private static readonly ConditionalWeakTable<object, object> Ros2Clients = new();

    /// <summary>The kind of interface a type name names, which decides the ROS 2 folder: <c>msg</c>, <c>srv</c> or <c>action</c>.</summary>
    public enum Kind
    {
        /// <summary>A message: <c>pkg/msg/Name</c>.</summary>
        Message,

        /// <summary>A service: <c>pkg/srv/Name</c>.</summary>
        Service,

        /// <summary>An action: <c>pkg/action/Name</c>.</summary>
        Action,
    }

    public static bool AreSame(string a, string b) =>
        string.Equals(Canonical(a), Canonical(b), StringComparison.Ordinal);

    /// <summary>The short form <c>pkg/Name</c> of a type name, the key under which a type is looked up.</summary>
    public static string Canonical(string type)
    {
        string[] parts = type.Trim().Split('/');
        return parts.Length == 3 && parts[1] is "msg" or "srv" or "action"
            ? parts[0] + "/" + parts[2]
            : type.Trim();
    }

    /// <summary>Notes that <paramref name="client"/> speaks ROS 2 (it sent an operation only ROS 2 has).</summary>
    public static void NoteRos2(object client) => Ros2Clients.AddOrUpdate(client, client);

    /// <summary>Whether <paramref name="client"/> has shown that it speaks ROS 2.</summary>
    public static bool IsRos2(object client) => Ros2Clients.TryGetValue(client, out _);

    /// <summary>
    /// <paramref name="type"/> as <paramref name="client"/>'s dialect writes it: a ROS 2 name notes
    /// the client as ROS 2 and stays as it is; a short name becomes <c>pkg/msg/Name</c> (or
    /// <c>srv</c>, <c>action</c>) for a ROS 2 client or when <paramref name="onlyRos2Defines"/>,
    /// and stays short otherwise. Anything that is not <c>pkg/Name</c> stays as written.
    /// </summary>
    public static string Complete(object client, string type, Kind kind, bool onlyRos2Defines = false)
    {
        string[] parts = type.Split('/', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
        if (parts.Length == 3 && parts[1] is "msg" or "srv" or "action")
        {
            NoteRos2(client);
            return type;
        }

        if (parts.Length != 2 || !(onlyRos2Defines || IsRos2(client)))
        {
            return type;
        }

        string folder = kind switch
        {
            Kind.Service => "srv",
            Kind.Action => "action",
            _ => "msg",
        };
        return $"{parts[0]}/{folder}/{parts[1]}";
    }
}

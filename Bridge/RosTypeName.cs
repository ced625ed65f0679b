namespace RosSharp.Bridge;

using System;

/// <summary>Compares ROS type names the way rosbridge accepts them: <c>pkg/msg/Name</c> and <c>pkg/Name</c> name the same type.</summary>
internal static class RosTypeName
{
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
}

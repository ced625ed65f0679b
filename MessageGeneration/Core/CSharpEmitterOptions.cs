namespace RosSharp.MessageGeneration;

using System;
using System.Collections.Generic;
using RosSharp.MessageGeneration.Internal;

/// <summary>Where the emitter puts each ROS package's classes.</summary>
public sealed class CSharpEmitterOptions
{
    /// <summary>ROS#'s layout: every package under <c>RosSharp.RosBridgeClient.MessageTypes</c>.</summary>
    public static CSharpEmitterOptions Default { get; } = new();

    /// <summary>The namespace under which each package gets its own (<c>RosSharp.RosBridgeClient.MessageTypes</c>).</summary>
    public string RootNamespace { get; init; } = "RosSharp.RosBridgeClient.MessageTypes";

    /// <summary>
    /// Whole namespaces for some packages, in place of ROS#'s rule: for example <c>my_robot_msgs</c>
    /// to <c>MyCompany.Robot.Messages</c>.
    /// </summary>
    public IReadOnlyDictionary<string, string> PackageNamespaces { get; init; } = new Dictionary<string, string>();

    /// <summary>
    /// The namespace of a package's classes: its entry in <see cref="PackageNamespaces"/>, else
    /// <see cref="RootNamespace"/> and ROS#'s name for it (<c>geometry_msgs</c> → <c>Geometry</c>,
    /// <c>std_srvs</c> → <c>Std</c>, <c>action_tutorials_interfaces</c> → <c>ActionTutorialsInterfaces</c>).
    /// </summary>
    /// <param name="packageName">A ROS package name.</param>
    public string NamespaceOf(string packageName)
    {
        if (packageName is null)
        {
            throw new ArgumentNullException(nameof(packageName));
        }

        return PackageNamespaces.TryGetValue(packageName, out string? space) ? space : RootNamespace + "." + CSharpNames.PackageName(packageName);
    }
}

namespace RosSharp.MessageGeneration.SourceGenerator.Internal;

using System;
using System.Collections.Generic;
using System.Collections.Immutable;
using System.Text.RegularExpressions;
using Microsoft.CodeAnalysis.Diagnostics;

/// <summary>What the project's properties say for every definition: the namespaces of some packages.</summary>
/// <param name="Namespaces">The valid entries of <c>RosPackageNamespaces</c>, in order.</param>
/// <param name="Invalid">The first entry that is not <c>package=Namespace</c>, or <c>null</c>.</param>
internal sealed record ProjectSettings(EquatableArray<PackageNamespace> Namespaces, string? Invalid)
{
    private static readonly Regex Package = new("^[A-Za-z][A-Za-z0-9_]*$", RegexOptions.CultureInvariant);
    private static readonly Regex Namespace = new(@"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$", RegexOptions.CultureInvariant);

    /// <summary>Reads <c>RosPackageNamespaces</c>: <c>std_msgs=My.Std;geometry_msgs=My.Geometry</c>.</summary>
    public static ProjectSettings Read(AnalyzerConfigOptions global)
    {
        var namespaces = ImmutableArray.CreateBuilder<PackageNamespace>();
        string? invalid = null;
        if (global.TryGetValue("build_property.RosPackageNamespaces", out string? value) && value is not null)
        {
            foreach (string entry in value.Split(new[] { ';', ',' }, StringSplitOptions.RemoveEmptyEntries))
            {
                string[] parts = entry.Split('=');
                if (parts.Length == 2 && Package.IsMatch(parts[0].Trim()) && Namespace.IsMatch(parts[1].Trim()))
                {
                    namespaces.Add(new PackageNamespace(parts[0].Trim(), parts[1].Trim()));
                }
                else if (entry.Trim().Length > 0)
                {
                    invalid ??= entry.Trim();
                }
            }
        }

        return new ProjectSettings(new EquatableArray<PackageNamespace>(namespaces.ToImmutable()), invalid);
    }

    /// <summary>The emitter's options: ROS#'s layout, with the project's entries in place of its rule for their packages.</summary>
    public CSharpEmitterOptions Options()
    {
        var map = new Dictionary<string, string>(StringComparer.Ordinal);
        foreach (PackageNamespace entry in Namespaces)
        {
            map[entry.Package] = entry.Namespace;
        }

        return new CSharpEmitterOptions { PackageNamespaces = map };
    }
}

namespace RosSharp.MessageGeneration.SourceGenerator.Internal;

/// <summary>One entry of the project's <c>RosPackageNamespaces</c>: the C# namespace of a ROS package's classes.</summary>
internal sealed record PackageNamespace(string Package, string Namespace);

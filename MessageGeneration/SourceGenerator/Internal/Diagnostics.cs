namespace RosSharp.MessageGeneration.SourceGenerator.Internal;

using Microsoft.CodeAnalysis;

/// <summary>The generator's diagnostics; all are errors, since each leaves a definition without its classes.</summary>
internal static class Diagnostics
{
    private const string Category = "RosSharp.MessageGeneration";

    public static readonly DiagnosticDescriptor InvalidDefinition = new(
        "RSMG001", "Invalid ROS interface definition", "{0}", Category, DiagnosticSeverity.Error, isEnabledByDefault: true);

    public static readonly DiagnosticDescriptor NoDialect = new(
        "RSMG002",
        "No ROS dialect",
        "No ROS dialect for '{0}': give the item RosDialect=\"ros1\" or \"ros2\", or set the project's RosDialect property",
        Category,
        DiagnosticSeverity.Error,
        isEnabledByDefault: true);

    public static readonly DiagnosticDescriptor UnknownDialect = new(
        "RSMG003", "Unknown ROS dialect", "The ROS dialect '{0}' is neither ros1 nor ros2", Category, DiagnosticSeverity.Error, isEnabledByDefault: true);

    public static readonly DiagnosticDescriptor NoPackage = new(
        "RSMG004", "No ROS package", "{0}", Category, DiagnosticSeverity.Error, isEnabledByDefault: true);

    public static readonly DiagnosticDescriptor DuplicateClass = new(
        "RSMG005", "Duplicate class", "{0}", Category, DiagnosticSeverity.Error, isEnabledByDefault: true);

    public static readonly DiagnosticDescriptor InvalidNamespaces = new(
        "RSMG006",
        "Invalid RosPackageNamespaces entry",
        "The RosPackageNamespaces entry '{0}' is not package=Namespace (a ROS package name, then a C# namespace); it is ignored",
        Category,
        DiagnosticSeverity.Error,
        isEnabledByDefault: true);
}

namespace RosSharp.MessageGeneration;

using System.Collections.Generic;

/// <summary>A parsed definition file: one message, a service's two or an action's three.</summary>
public sealed class InterfaceDefinition
{
    internal InterfaceDefinition(string packageName, string name, InterfaceKind kind, RosDialect dialect, string fileName, string rosTypeName, IReadOnlyList<MessageDefinition> messages)
    {
        PackageName = packageName;
        Name = name;
        Kind = kind;
        Dialect = dialect;
        FileName = fileName;
        RosTypeName = rosTypeName;
        Messages = messages;
    }

    /// <summary>The ROS package.</summary>
    public string PackageName { get; }

    /// <summary>The interface's name, the file's name without its extension (<c>Fibonacci</c>).</summary>
    public string Name { get; }

    /// <summary>Message, service or action.</summary>
    public InterfaceKind Kind { get; }

    /// <summary>The dialect it was parsed as.</summary>
    public RosDialect Dialect { get; }

    /// <summary>The file name as given to the parser (errors name it).</summary>
    public string FileName { get; }

    /// <summary>The interface's own type name: <c>pkg/Name</c> in ROS 1; <c>pkg/msg/Name</c>, <c>pkg/srv/Name</c> or <c>pkg/action/Name</c> in ROS 2.</summary>
    public string RosTypeName { get; }

    /// <summary>The messages: one for a message; request and response for a service; goal, result and feedback for an action.</summary>
    public IReadOnlyList<MessageDefinition> Messages { get; }
}

namespace RosSharp.MessageGeneration;

using System.Collections.Generic;

/// <summary>One message: a whole <c>.msg</c>, or one part of a <c>.srv</c> or <c>.action</c>.</summary>
public sealed class MessageDefinition
{
    internal MessageDefinition(string packageName, string name, string rosMessageName, string? comment, IReadOnlyList<ConstantDefinition> constants, IReadOnlyList<FieldDefinition> fields)
    {
        PackageName = packageName;
        Name = name;
        RosMessageName = rosMessageName;
        Comment = comment;
        Constants = constants;
        Fields = fields;
    }

    /// <summary>The ROS package the message belongs to.</summary>
    public string PackageName { get; }

    /// <summary>The message's own name, which is also its class name: <c>Point</c>, <c>TriggerRequest</c>, <c>FibonacciGoal</c>.</summary>
    public string Name { get; }

    /// <summary>The type name rosbridge knows it by, as ROS# writes it into <c>RosMessageName</c>.</summary>
    public string RosMessageName { get; }

    /// <summary>The comment at the top of the message, set apart from the first field by a blank line, or <c>null</c>.</summary>
    public string? Comment { get; }

    /// <summary>The constants, in definition order.</summary>
    public IReadOnlyList<ConstantDefinition> Constants { get; }

    /// <summary>The fields, in definition order (which is also the order on the wire).</summary>
    public IReadOnlyList<FieldDefinition> Fields { get; }
}

namespace RosSharp.MessageGeneration;

using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using RosSharp.MessageGeneration.Internal;

/// <summary>
/// Writes C# message classes in ROS#'s shape for a parsed definition: one file per class, each a
/// <c>RosSharp.RosBridgeClient.Message</c> with its <c>RosMessageName</c>, constants, fields as
/// properties named as defined, a constructor of defaults and one taking every field; for an action
/// also its wrappers (<c>&lt;Name&gt;ActionGoal</c>, <c>…ActionResult</c>, <c>…ActionFeedback</c>,
/// <c>&lt;Name&gt;Action</c>) on the action bases of the definition's dialect (RosSharp.MessageTypes.Ros1 or .Ros2).
/// </summary>
public static class CSharpEmitter
{
    private const string MessageTypes = "global::RosSharp.RosBridgeClient.MessageTypes";

    /// <summary>Emits the classes of <paramref name="definition"/>.</summary>
    /// <param name="definition">A definition from <see cref="InterfaceParser.Parse"/>.</param>
    /// <param name="options">Where packages go; <see cref="CSharpEmitterOptions.Default"/> when <c>null</c>.</param>
    /// <returns>The files, messages first in definition order, then an action's wrappers.</returns>
    /// <exception cref="MessageDefinitionException">A name that ROS allows but C# cannot compile as a member (the class's own name, <c>RosMessageName</c>).</exception>
    public static IReadOnlyList<GeneratedFile> Emit(InterfaceDefinition definition, CSharpEmitterOptions? options = null)
    {
        if (definition is null)
        {
            throw new ArgumentNullException(nameof(definition));
        }

        options ??= CSharpEmitterOptions.Default;
        var files = new List<GeneratedFile>();
        string space = options.NamespaceOf(definition.PackageName);
        string[] parts = definition.Kind switch
        {
            InterfaceKind.Service => new[] { "request", "response" },
            InterfaceKind.Action => new[] { "goal", "result", "feedback" },
            _ => new[] { "" },
        };
        for (int i = 0; i < definition.Messages.Count; i++)
        {
            MessageDefinition message = definition.Messages[i];
            string summary = definition.Kind == InterfaceKind.Message
                ? $"The ROS message <c>{definition.RosTypeName}</c>."
                : $"The {parts[i]} of the ROS {(definition.Kind == InterfaceKind.Service ? "service" : "action")} <c>{definition.RosTypeName}</c>.";
            files.Add(new GeneratedFile(message.Name + ".cs", space, message.Name, EmitMessage(definition, message, message.Name, message.RosMessageName, space, summary, options)));
        }

        if (definition.Kind == InterfaceKind.Service && definition.Dialect == RosDialect.Ros2)
        {
            // ROS 2 names a service's two messages <Name>_Request and <Name>_Response (rosidl's
            // pkg/srv/<Name>_Request), and ROS#'s ROS 2 library has a class of each name besides
            // <Name>Request and <Name>Response; code written against either name compiles here.
            for (int i = 0; i < definition.Messages.Count; i++)
            {
                MessageDefinition message = definition.Messages[i];
                string name = definition.Name + "_" + (i == 0 ? "Request" : "Response");
                string summary = $"The {parts[i]} of the ROS service <c>{definition.RosTypeName}</c> under ROS 2's own name for it, the same fields as <see cref=\"{message.Name}\"/>.";
                string rosName = definition.RosTypeName + "_" + (i == 0 ? "Request" : "Response");
                files.Add(new GeneratedFile(name + ".cs", space, name, EmitMessage(definition, message, name, rosName, space, summary, options)));
            }
        }

        if (definition.Kind == InterfaceKind.Action)
        {
            files.AddRange(EmitActionWrappers(definition, space));
        }

        return files;
    }

    private static string EmitMessage(InterfaceDefinition definition, MessageDefinition message, string className, string rosMessageName, string space, string summary, CSharpEmitterOptions options)
    {
        // Names ROS allows that a C# class cannot hold: its own name (CS0542) and the type-name constant.
        foreach ((string name, int line) in message.Constants.Select(constant => (constant.Name, constant.Line)).Concat(message.Fields.Select(field => (field.Name, field.Line))))
        {
            if (name == className || name == "RosMessageName")
            {
                throw new MessageDefinitionException(definition.FileName, line, $"'{name}' cannot be a member of the C# class {className}: it is {(name == className ? "the class's own name" : "the constant that holds the ROS type name")}");
            }
        }

        var code = new CodeWriter(definition, space);
        code.Summary(summary);
        code.Text("remarks", message.Comment);
        code.Line($"public class {className} : Message");
        code.Open();
        code.RosMessageName(rosMessageName);
        foreach (ConstantDefinition constant in message.Constants)
        {
            code.Blank();
            Document(code, constant.Comment, $"The constant <c>{constant.Name}</c>.");
            code.Line($"public const {TypeName(constant.Type, options)} {CSharpNames.Identifier(constant.Name)} = {Literal(constant.Type, constant.Value)};");
        }

        foreach (FieldDefinition field in message.Fields)
        {
            code.Blank();
            Document(code, field.Comment, $"The field <c>{field.Name}</c>.");
            code.Line($"/// <remarks>ROS type: <c>{CSharpNames.Xml(field.Type.ToString())}</c>.</remarks>");
            code.Line($"public {TypeName(field.Type, options)} {CSharpNames.Identifier(field.Name)} {{ get; set; }}");
        }

        code.Blank();
        code.Summary("Creates the message with each field at its default: zero, empty, or the definition's default value; fixed-size arrays at their length.");
        code.Line($"public {className}()");
        code.Open();
        foreach (FieldDefinition field in message.Fields)
        {
            string name = CSharpNames.Identifier(field.Name);
            code.Line($"this.{name} = {Initial(field, options)};");
            if (field.Type.Array == ArrayKind.Fixed && field.DefaultValue is null && ElementInitial(field.Type.Element, options) is string element)
            {
                code.Line($"for (int i = 0; i < this.{name}.Length; i++)");
                code.Open();
                code.Line($"this.{name}[i] = {element};");
                code.Close();
            }
        }

        code.Close();
        if (message.Fields.Count > 0)
        {
            code.Blank();
            code.Summary("Creates the message with each field given.");
            string parameters = string.Join(", ", message.Fields.Select(field => $"{TypeName(field.Type, options)} {CSharpNames.Identifier(field.Name)}"));
            code.Line($"public {className}({parameters})");
            code.Open();
            foreach (FieldDefinition field in message.Fields)
            {
                string name = CSharpNames.Identifier(field.Name);
                code.Line($"this.{name} = {name};");
            }

            code.Close();
        }

        code.Close();
        return code.ToString();
    }

    private static IEnumerable<GeneratedFile> EmitActionWrappers(InterfaceDefinition definition, string space)
    {
        string name = definition.Name;
        string goal = name + "Goal", result = name + "Result", feedback = name + "Feedback";
        bool ros1 = definition.Dialect == RosDialect.Ros1;
        string prefix = ros1 ? definition.PackageName + "/" : definition.PackageName + "/action/";
        string bases = ros1 ? MessageTypes + ".Actionlib" : MessageTypes + ".Action";
        string Local(string type) => $"global::{space}.{type}";

        // ROS 1: the messages on the action's five topics (actionlib's generated ones). ROS 2: the
        // rosbridge operations' shapes that RosSharp's ROS 2 ActionClient and ActionServer take.
        // A field type with a dot is the dialect's standard message: the base class fixes it, whatever
        // the options say of std_msgs; a C# keyword is itself; any other is this action's part. Each
        // wrapper's constructor takes the parameters ROS#'s generated one takes, in its order, so code
        // written against ROS#'s wrappers compiles here.
        var wrappers = ros1
            ? new[]
            {
                (Class: name + "ActionGoal", Base: "ActionGoal", Part: goal, Doc: $"The goal of <c>{definition.RosTypeName}</c> as it travels on <c>&lt;action&gt;/goal</c>: header, goal id and goal.", Fields: new[] { ("Std.Header", "header"), ("Actionlib.GoalID", "goal_id"), (goal, "goal") }),
                (Class: name + "ActionResult", Base: "ActionResult", Part: result, Doc: $"The result of <c>{definition.RosTypeName}</c> as it travels on <c>&lt;action&gt;/result</c>: header, status and result.", Fields: new[] { ("Std.Header", "header"), ("Actionlib.GoalStatus", "status"), (result, "result") }),
                (Class: name + "ActionFeedback", Base: "ActionFeedback", Part: feedback, Doc: $"The feedback of <c>{definition.RosTypeName}</c> as it travels on <c>&lt;action&gt;/feedback</c>: header, status and feedback.", Fields: new[] { ("Std.Header", "header"), ("Actionlib.GoalStatus", "status"), (feedback, "feedback") }),
            }
            : new[]
            {
                (Class: name + "ActionGoal", Base: "ActionGoal", Part: goal, Doc: $"A goal of <c>{definition.RosTypeName}</c> as rosbridge's <c>send_action_goal</c> carries it.", Fields: new[] { ("Std.Header", "header"), ("Action.GoalInfo", "goalInfo"), (goal, "args") }),
                (Class: name + "ActionResult", Base: "ActionResult", Part: result, Doc: $"A result of <c>{definition.RosTypeName}</c> as rosbridge's <c>action_result</c> carries it.", Fields: new[] { ("Std.Header", "header"), ("string", "action"), ("sbyte", "status"), ("bool", "result"), ("string", "id"), (result, "values") }),
                (Class: name + "ActionFeedback", Base: "ActionFeedback", Part: feedback, Doc: $"A feedback of <c>{definition.RosTypeName}</c> as rosbridge's <c>action_feedback</c> carries it.", Fields: new[] { ("Std.Header", "header"), ("string", "id"), ("string", "action"), (feedback, "values") }),
            };
        foreach (var wrapper in wrappers)
        {
            var code = new CodeWriter(definition, space);
            code.Summary(wrapper.Doc);
            code.Line($"public class {wrapper.Class} : {bases}.{wrapper.Base}<{Local(wrapper.Part)}>");
            code.Open();
            code.RosMessageName(prefix + wrapper.Class);
            code.Blank();
            code.Summary("Creates the message with each field at its default.");
            code.Line($"public {wrapper.Class}()");
            code.Open();
            code.Close();
            if (wrapper.Fields.Length > 0)
            {
                code.Blank();
                code.Summary("Creates the message with each field given.");
                string Type(string type) => type is "string" or "sbyte" or "bool" ? type : type.IndexOf('.') >= 0 ? MessageTypes + "." + type : Local(type);
                code.Line($"public {wrapper.Class}({string.Join(", ", wrapper.Fields.Select(field => $"{Type(field.Item1)} {field.Item2}"))})");
                code.Open();
                foreach ((string _, string field) in wrapper.Fields)
                {
                    code.Line($"this.{field} = {field};");
                }

                code.Close();
            }

            code.Close();
            yield return new GeneratedFile(wrapper.Class + ".cs", space, wrapper.Class, code.ToString());
        }

        var action = new CodeWriter(definition, space);
        string actionClass = name + "Action";
        action.Summary($"The messages of the ROS action <c>{definition.RosTypeName}</c> together, as ROS# shapes them.");
        action.Line($"public class {actionClass} : {bases}.Action<{Local(name + "ActionGoal")}, {Local(name + "ActionResult")}, {Local(name + "ActionFeedback")}, {Local(goal)}, {Local(result)}, {Local(feedback)}>");
        action.Open();

        // ROS 1 names the message <Name>Action; rosbridge's ROS 2 action operations take the action's own type name.
        action.RosMessageName(ros1 ? prefix + actionClass : definition.RosTypeName);
        if (ros1)
        {
            // ROS#'s ROS 1 actions take their three messages; its ROS 2 ones only the default constructor.
            action.Blank();
            action.Summary("Creates the action with each message at its default.");
            action.Line($"public {actionClass}()");
            action.Open();
            action.Close();
            action.Blank();
            action.Summary("Creates the action with each message given.");
            action.Line($"public {actionClass}({Local(name + "ActionGoal")} action_goal, {Local(name + "ActionResult")} action_result, {Local(name + "ActionFeedback")} action_feedback)");
            action.Open();
            action.Line("this.action_goal = action_goal;");
            action.Line("this.action_result = action_result;");
            action.Line("this.action_feedback = action_feedback;");
            action.Close();
        }

        action.Close();
        yield return new GeneratedFile(actionClass + ".cs", space, actionClass, action.ToString());
    }

    /// <summary>The definition's comment as the summary, or our words when it has none.</summary>
    private static void Document(CodeWriter code, string? comment, string fallback)
    {
        if (comment is null)
        {
            code.Summary(fallback);
        }
        else
        {
            code.Text("summary", comment);
        }
    }

    /// <summary>The C# type of a field.</summary>
    private static string TypeName(FieldType type, CSharpEmitterOptions options)
    {
        string element = type.IsPrimitive
            ? Primitives.IsTime(type.Name)
                ? $"global::{options.NamespaceOf("std_msgs")}.{(type.Name == "time" ? "Time" : "Duration")}"
                : Primitives.CSharpType(type.Name)
            : $"global::{options.NamespaceOf(type.Package!)}.{type.Name}";
        return type.Array == ArrayKind.None ? element : element + "[]";
    }

    /// <summary>What the default constructor assigns.</summary>
    private static string Initial(FieldDefinition field, CSharpEmitterOptions options)
    {
        FieldType type = field.Type;
        string typeName = TypeName(type, options);
        if (type.Array == ArrayKind.None)
        {
            return field.DefaultValue is { } value ? Literal(type, value) : ElementInitial(type, options) ?? (Primitives.CSharpType(type.Name) == "bool" ? "false" : "0");
        }

        string elementType = typeName.Substring(0, typeName.Length - 2);
        if (field.DefaultValue is IReadOnlyList<object> values)
        {
            return values.Count == 0 ? $"global::System.Array.Empty<{elementType}>()" : $"new {elementType}[] {{ {string.Join(", ", values.Select(value => Literal(type.Element, value)))} }}";
        }

        return type.Array == ArrayKind.Fixed
            ? $"new {elementType}[{type.ArrayLength!.Value.ToString(CultureInfo.InvariantCulture)}]"
            : $"global::System.Array.Empty<{elementType}>()";
    }

    /// <summary>The initial value of one element that is an object (a string or a message), or <c>null</c> for a number.</summary>
    private static string? ElementInitial(FieldType element, CSharpEmitterOptions options) =>
        element.IsPrimitive && !Primitives.IsTime(element.Name)
            ? Primitives.IsString(element.Name) ? "\"\"" : null
            : $"new {TypeName(element, options)}()";

    /// <summary>A C# literal of a parsed value.</summary>
    private static string Literal(FieldType type, object value) => value switch
    {
        bool flag => flag ? "true" : "false",
        string text => CSharpNames.StringLiteral(text),
        double number when Primitives.CSharpType(type.Name) == "float" => ((float)number).ToString("R", CultureInfo.InvariantCulture) + "f",
        double number => FloatingLiteral(number),
        long integer => integer.ToString(CultureInfo.InvariantCulture),
        ulong integer => integer.ToString(CultureInfo.InvariantCulture) + "UL",
        _ => throw new ArgumentException($"Unexpected value {value}.", nameof(value)),
    };

    private static string FloatingLiteral(double number)
    {
        string text = number.ToString("R", CultureInfo.InvariantCulture);
        return text.IndexOf('.') >= 0 || text.IndexOf('E') >= 0 ? text : text + ".0";
    }

    /// <summary>Builds one file: the header, the namespace, then indented members.</summary>
    private sealed class CodeWriter
    {
        private readonly StringBuilder text = new();
        private int depth;

        public CodeWriter(InterfaceDefinition definition, string space)
        {
            text.Append("// <auto-generated>\n")
                .Append("// Generated by RosSharp.MessageGeneration from ").Append(definition.PackageName).Append('/').Append(Path.GetFileName(definition.FileName))
                .Append(" (").Append(definition.Dialect == RosDialect.Ros1 ? "ROS 1" : "ROS 2").Append("). Do not edit: regenerate it.\n")
                .Append("// </auto-generated>\n")
                .Append("#nullable enable\n\n")
                .Append("namespace ").Append(space).Append(";\n\n")
                .Append("using RosSharp.RosBridgeClient;\n\n");
        }

        /// <summary>The file's text so far.</summary>
        public override string ToString() => text.ToString();

        public void Line(string line) => text.Append(' ', depth * 4).Append(line).Append('\n');

        public void Blank() => text.Append('\n');

        public void Open()
        {
            Line("{");
            depth++;
        }

        public void Close()
        {
            depth--;
            Line("}");
        }

        public void RosMessageName(string name)
        {
            Summary("The ROS type name.");
            Line($"public const string RosMessageName = {CSharpNames.StringLiteral(name)};");
        }

        /// <summary>A summary of our own words, already XML.</summary>
        public void Summary(string markup) => Line($"/// <summary>{markup}</summary>");

        /// <summary>A doc element of a definition's own text (a comment), escaped line by line; nothing for <c>null</c>.</summary>
        public void Text(string tag, string? text)
        {
            if (text is null)
            {
                return;
            }

            string[] lines = text.Split('\n');
            if (lines.Length == 1)
            {
                Line($"/// <{tag}>{CSharpNames.Xml(text)}</{tag}>");
                return;
            }

            Line($"/// <{tag}>");
            foreach (string line in lines)
            {
                Line(("/// " + CSharpNames.Xml(line)).TrimEnd());
            }

            Line($"/// </{tag}>");
        }
    }
}

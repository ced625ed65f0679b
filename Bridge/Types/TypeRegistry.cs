namespace RosSharp.Bridge.Types;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.IO;
using System.Reflection;
using RosSharp.MessageGeneration;

/// <summary>
/// The message, service and action types the bridge has definitions for: the vendored
/// <c>MessageTypes/Definitions</c> of both dialects, embedded in the assembly, each file parsed with
/// <see cref="InterfaceParser"/> the first time a type needs it and compiled into a
/// <see cref="MessageShape"/> once. Lookups are cached by the name a client wrote, so a type
/// without a definition costs one dictionary read per message.
/// </summary>
/// <remarks>
/// Dialect by name: <c>pkg/msg/Name</c> (and <c>srv</c>, <c>action</c>) is ROS 2;
/// <c>pkg/Name</c> is ROS 1 where ROS 1 defines it and ROS 2 where ROS 2 does, as rosbridge's
/// ROS 2 <c>ros_loader</c> also takes it. ROS 2 actions are ROS 2 only. ROS 1's actionlib
/// messages (<c>XActionGoal</c>, <c>XGoal</c>, …) are derived from the <c>.action</c> as genaction does.
/// </remarks>
internal sealed class TypeRegistry
{
    // Names come from clients: past this many, lookups are answered without being remembered.
    private const int MaxCachedNames = 4096;

    private static readonly Assembly Resources = typeof(TypeRegistry).Assembly;

    private readonly Func<string, string?> read;
    private readonly object gate = new();
    private readonly Dictionary<string, InterfaceDefinition?> files = new(StringComparer.Ordinal);
    private readonly Dictionary<string, MessageShape?> shapes = new(StringComparer.Ordinal);
    private readonly ConcurrentDictionary<string, MessageConformer?> messages = new(StringComparer.Ordinal);
    private readonly ConcurrentDictionary<string, ServiceTypes?> services = new(StringComparer.Ordinal);
    private readonly ConcurrentDictionary<string, ActionTypes?> actions = new(StringComparer.Ordinal);

    /// <param name="read">The text of a definition by its path, <c>ros1/std_msgs/msg/String.msg</c>, or <c>null</c> when there is none.</param>
    public TypeRegistry(Func<string, string?> read)
    {
        this.read = read;
    }

    /// <summary>The vendored definitions of both dialects.</summary>
    public static TypeRegistry Standard { get; } = new(ReadEmbedded);

    /// <summary>The paths of the embedded definitions, <c>ros2/std_msgs/msg/String.msg</c>.</summary>
    public static IEnumerable<string> EmbeddedPaths => Resources.GetManifestResourceNames();

    /// <summary>The message type named <paramref name="type"/>, or <c>null</c> when the bridge has no definition of it (and of everything it nests).</summary>
    public MessageConformer? Message(string type) => Cached(messages, type, FindMessage);

    /// <summary>The service type named <paramref name="type"/>, or <c>null</c>.</summary>
    public ServiceTypes? Service(string type) => Cached(services, type, FindService);

    /// <summary>The ROS 2 action type named <paramref name="type"/>, or <c>null</c>.</summary>
    public ActionTypes? Action(string type) => Cached(actions, type, FindAction);

    private static T? Cached<T>(ConcurrentDictionary<string, T?> cache, string type, Func<string, T?> find)
        where T : class
    {
        if (cache.TryGetValue(type, out T? known))
        {
            return known;
        }

        T? found = find(type);
        if (cache.Count < MaxCachedNames)
        {
            cache.TryAdd(type, found);
        }

        return found;
    }

    /// <summary>An embedded definition's text by its path, or <c>null</c>.</summary>
    public static string? ReadEmbedded(string path)
    {
        using Stream? stream = Resources.GetManifestResourceStream(path);
        if (stream is null)
        {
            return null;
        }

        using var reader = new StreamReader(stream);
        return reader.ReadToEnd();
    }

    /// <summary>Package and name, and whether the name's form says ROS 2; <c>null</c> for no type name.</summary>
    private static (string Package, string Name, bool Ros2)? Split(string type)
    {
        // As rosbridge's ros_loader: empty parts between slashes are dropped.
        string[] parts = type.Split('/', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
        return parts.Length switch
        {
            2 => (parts[0], parts[1], false),
            3 => (parts[0], parts[2], true),
            _ => null,
        };
    }

    private static RosDialect[] Dialects(bool ros2) => ros2 ? new[] { RosDialect.Ros2 } : new[] { RosDialect.Ros1, RosDialect.Ros2 };

    private static string Folder(RosDialect dialect) => dialect == RosDialect.Ros1 ? "ros1" : "ros2";

    private MessageConformer? FindMessage(string type)
    {
        if (Split(type) is not var (package, name, ros2))
        {
            return null;
        }

        var found = new List<MessageShape>();
        lock (gate)
        {
            foreach (RosDialect dialect in Dialects(ros2))
            {
                if (Shape(dialect, package, name) is { } shape)
                {
                    found.Add(shape);
                }
            }
        }

        return found.Count == 0 ? null : new MessageConformer(found);
    }

    private ServiceTypes? FindService(string type)
    {
        if (Split(type) is not var (package, name, ros2))
        {
            return null;
        }

        var requests = new List<MessageShape>();
        var responses = new List<MessageShape>();
        lock (gate)
        {
            foreach (RosDialect dialect in Dialects(ros2))
            {
                if (File(dialect, package, "srv", name) is not { } service)
                {
                    continue;
                }

                MessageShape? request = Compile(dialect, service.Messages[0], PartName(dialect, package, "srv", name, "Request"));
                MessageShape? response = Compile(dialect, service.Messages[1], PartName(dialect, package, "srv", name, "Response"));
                if (request is not null && response is not null)
                {
                    requests.Add(request);
                    responses.Add(response);
                }
            }
        }

        return requests.Count == 0 ? null : new ServiceTypes(new MessageConformer(requests), new MessageConformer(responses));
    }

    private ActionTypes? FindAction(string type)
    {
        if (Split(type) is not var (package, name, _))
        {
            return null;
        }

        lock (gate)
        {
            if (File(RosDialect.Ros2, package, "action", name) is not { } action)
            {
                return null;
            }

            MessageShape? goal = Compile(RosDialect.Ros2, action.Messages[0], PartName(RosDialect.Ros2, package, "action", name, "Goal"));
            MessageShape? result = Compile(RosDialect.Ros2, action.Messages[1], PartName(RosDialect.Ros2, package, "action", name, "Result"));
            MessageShape? feedback = Compile(RosDialect.Ros2, action.Messages[2], PartName(RosDialect.Ros2, package, "action", name, "Feedback"));
            return goal is null || result is null || feedback is null
                ? null
                : new ActionTypes(new MessageConformer(new[] { goal }), new MessageConformer(new[] { result }), new MessageConformer(new[] { feedback }));
        }
    }

    // The names rosbridge's refusals use: genpy's (AddTwoIntsRequest) and rosidl's (AddTwoInts_Request).
    private static string PartName(RosDialect dialect, string package, string folder, string name, string part) =>
        dialect == RosDialect.Ros1 ? $"{package}/{name}{part}" : $"{package}/{folder}/{name}_{part}";

    /// <summary>The parsed file, or <c>null</c> when there is none (or it does not parse). Under <see cref="gate"/>.</summary>
    private InterfaceDefinition? File(RosDialect dialect, string package, string folder, string name)
    {
        string extension = folder == "msg" ? ".msg" : "." + folder;
        string path = $"{Folder(dialect)}/{package}/{folder}/{name}{extension}";
        if (!files.TryGetValue(path, out InterfaceDefinition? definition))
        {
            definition = Parse(package, path, read(path), dialect);
            // Misses come from names clients make up: remembered only while there are few.
            if (definition is not null || files.Count < MaxCachedNames)
            {
                files[path] = definition;
            }
        }

        return definition;
    }

    private static InterfaceDefinition? Parse(string package, string path, string? text, RosDialect dialect)
    {
        if (text is null)
        {
            return null;
        }

        try
        {
            return InterfaceParser.Parse(package, path, text, dialect);
        }
        catch (Exception e) when (e is MessageDefinitionException or ArgumentException)
        {
            // A name that is no ROS name, or a definition that does not parse: a type the bridge does not know.
            return null;
        }
    }

    /// <summary>The compiled message <paramref name="package"/>/<paramref name="name"/>, or <c>null</c>. Under <see cref="gate"/>.</summary>
    private MessageShape? Shape(RosDialect dialect, string package, string name)
    {
        string key = $"{Folder(dialect)}:{package}/{name}";
        if (shapes.TryGetValue(key, out MessageShape? known))
        {
            return known;
        }

        string typeName = dialect == RosDialect.Ros1 ? $"{package}/{name}" : $"{package}/msg/{name}";
        MessageDefinition? definition = File(dialect, package, "msg", name)?.Messages[0];
        if (definition is null)
        {
            (definition, typeName) = ActionPart(dialect, package, name, typeName);
        }

        // A miss is not remembered here: the key is also the compiled name of a service's request
        // or response (pkg/srv/Name_Request is pkg/Name_Request canonically), so a message lookup
        // of that name, which finds no .msg, would make the service unknown for every bridge in
        // the process after it. File remembers the missing file; that keeps a miss cheap.
        return definition is null ? null : Compile(dialect, definition, typeName);
    }

    /// <summary>A message an <c>.action</c> makes: its goal, result or feedback, and in ROS 1 genaction's wrappers.</summary>
    private (MessageDefinition? Definition, string TypeName) ActionPart(RosDialect dialect, string package, string name, string typeName)
    {
        string[] parts = { "Goal", "Result", "Feedback" };
        for (int i = 0; i < parts.Length; i++)
        {
            if (name.EndsWith(parts[i], StringComparison.Ordinal)
                && File(dialect, package, "action", name[..^parts[i].Length]) is { } action)
            {
                return (action.Messages[i], dialect == RosDialect.Ros1 ? typeName : $"{package}/action/{name}");
            }
        }

        if (dialect != RosDialect.Ros1)
        {
            return (null, typeName);
        }

        (string Suffix, string Text)[] wrappers =
        {
            ("ActionGoal", "std_msgs/Header header\nactionlib_msgs/GoalID goal_id\n{0}Goal goal\n"),
            ("ActionResult", "std_msgs/Header header\nactionlib_msgs/GoalStatus status\n{0}Result result\n"),
            ("ActionFeedback", "std_msgs/Header header\nactionlib_msgs/GoalStatus status\n{0}Feedback feedback\n"),
            ("Action", "{0}ActionGoal action_goal\n{0}ActionResult action_result\n{0}ActionFeedback action_feedback\n"),
        };
        foreach ((string suffix, string text) in wrappers)
        {
            string action = name.EndsWith(suffix, StringComparison.Ordinal) ? name[..^suffix.Length] : "";
            if (action.Length > 0 && File(dialect, package, "action", action) is not null)
            {
                string definition = string.Format(System.Globalization.CultureInfo.InvariantCulture, text, action);
                return (Parse(package, $"{name}.msg", definition, dialect)?.Messages[0], typeName);
            }
        }

        return (null, typeName);
    }

    private MessageShape? Remember(string key, MessageShape? shape)
    {
        if (shape is not null || shapes.Count < MaxCachedNames)
        {
            shapes[key] = shape;
        }
        else
        {
            shapes.Remove(key);
        }

        return shape;
    }

    /// <summary>Compiles a message and, first, every message it nests; <c>null</c> when one of them has no definition. Under <see cref="gate"/>.</summary>
    private MessageShape? Compile(RosDialect dialect, MessageDefinition definition, string typeName)
    {
        string key = $"{Folder(dialect)}:{RosTypeName.Canonical(typeName)}";
        if (shapes.TryGetValue(key, out MessageShape? known))
        {
            return known;
        }

        // Unknown while it compiles: a definition that nests itself ends as unknown, not in a loop.
        shapes[key] = null;
        MessageShape? compiled = CompileFields(dialect, definition, typeName);
        return Remember(key, compiled);
    }

    private MessageShape? CompileFields(RosDialect dialect, MessageDefinition definition, string typeName)
    {
        var shape = new MessageShape(typeName, dialect);
        var fields = new FieldShape[definition.Fields.Count];
        for (int i = 0; i < fields.Length; i++)
        {
            FieldDefinition field = definition.Fields[i];
            if (Element(dialect, field.Type) is not { } element)
            {
                return null;
            }

            fields[i] = new FieldShape(field.Name, element, field.Type.Array, field.Type.ArrayLength, IsBinary(dialect, field.Type), field.Type.ToString(), Defaults.Of(field, element, IsBinary(dialect, field.Type)));
        }

        shape.Complete(fields, Defaults.Message(fields));
        return shape;
    }

    // rosbridge reads base64 for uint8[] and char[] of any bound in ROS 1; in ROS 2 for the
    // unbounded and fixed ones (its pattern misses sequence<uint8, N>), and byte is octet there, not binary.
    private static bool IsBinary(RosDialect dialect, FieldType type) =>
        type.IsPrimitive && type.Name is "uint8" or "char" && type.Array != ArrayKind.None
        && (dialect == RosDialect.Ros1 || type.Array != ArrayKind.Bounded);

    private ValueShape? Element(RosDialect dialect, FieldType type)
    {
        string rosName = type.Element.ToString();
        if (!type.IsPrimitive)
        {
            if (dialect == RosDialect.Ros2 && type.Package == "builtin_interfaces" && type.Name is "Time" or "Duration")
            {
                return new ValueShape(type.Name == "Time" ? ValueKind.Ros2Time : ValueKind.Ros2Duration, rosName);
            }

            return Shape(dialect, type.Package!, type.Name) is { } nested ? new ValueShape(ValueKind.Message, nested.TypeName, message: nested) : null;
        }

        ValueKind? kind = type.Name switch
        {
            "bool" => ValueKind.Bool,
            "int8" => ValueKind.Int8,
            "uint8" or "char" => ValueKind.UInt8,
            // ROS 1's byte is int8's alias; ROS 2's is octet, 0 to 255 (rosbridge makes bytes([value])).
            "byte" => dialect == RosDialect.Ros1 ? ValueKind.Int8 : ValueKind.UInt8,
            "int16" => ValueKind.Int16,
            "uint16" => ValueKind.UInt16,
            "int32" => ValueKind.Int32,
            "uint32" => ValueKind.UInt32,
            "int64" => ValueKind.Int64,
            "uint64" => ValueKind.UInt64,
            "float32" => ValueKind.Float32,
            "float64" => ValueKind.Float64,
            "string" or "wstring" => ValueKind.String,
            "time" => ValueKind.Ros1Time,
            "duration" => ValueKind.Ros1Duration,
            _ => null,
        };
        return kind is { } known ? new ValueShape(known, rosName, type.StringBound) : null;
    }
}

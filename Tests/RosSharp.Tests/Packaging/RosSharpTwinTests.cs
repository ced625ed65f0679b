namespace RosSharp.Tests.Packaging;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Text.RegularExpressions;
using System.Threading.Tasks;
using Xunit;
using Xunit.Abstractions;
using Ros1Header = RosSharp.RosBridgeClient.MessageTypes.Std.Header;
using Ros2Header = ros2::RosSharp.RosBridgeClient.MessageTypes.Std.Header;

/// <summary>
/// ROS#'s message classes (their names and types, extracted into
/// <c>Tests/RosSharpUpstream/message-classes.tsv</c>) against ours: a class is a twin when the same
/// dialect's assembly has a class of the same namespace and name whose public fields and properties
/// have the same names and types in the same order, base class members first, whose constants
/// have the same names and types, and which has each of ROS#'s public constructors (the same parameter
/// types in the same order). Code written against ROS#'s class compiles against its twin.
/// </summary>
[TestKind(Kind.Packaging)]
public class RosSharpTwinTests
{
    /// <summary>The share of ROS#'s classes that must have a twin: at least 95%.</summary>
    private const double Required = 0.95;

    private static readonly Dictionary<string, Assembly> Assemblies = new(StringComparer.Ordinal)
    {
        ["ros1"] = typeof(Ros1Header).Assembly,
        ["ros2"] = typeof(Ros2Header).Assembly,
    };

    private static readonly Dictionary<Type, string> Keywords = new()
    {
        [typeof(bool)] = "bool", [typeof(sbyte)] = "sbyte", [typeof(byte)] = "byte", [typeof(short)] = "short",
        [typeof(ushort)] = "ushort", [typeof(int)] = "int", [typeof(uint)] = "uint", [typeof(long)] = "long",
        [typeof(ulong)] = "ulong", [typeof(float)] = "float", [typeof(double)] = "double", [typeof(string)] = "string",
        [typeof(char)] = "char",
    };

    private static readonly Regex Listed = new(@"^- `(ros[12]) ([\w.]+)`", RegexOptions.Compiled);

    private readonly ITestOutputHelper output;

    /// <summary>Creates the test with xunit's output.</summary>
    public RosSharpTwinTests(ITestOutputHelper output) => this.output = output;

    [Fact(Timeout = 120_000)]
    public async Task At_least_95_percent_of_RosSharps_message_classes_have_a_twin_and_every_other_is_listed_with_why()
    {
        await Task.Yield(); // async only so that xunit's Timeout applies
        IReadOnlyList<UpstreamClass> upstream = ReadUpstream();
        Dictionary<string, string> listed = ReadListed();
        var differences = upstream.ToDictionary(c => c.Key, Difference, StringComparer.Ordinal);
        int twins = differences.Count(pair => pair.Value is null);
        double share = (double)twins / upstream.Count;
        output.WriteLine($"{twins} of {upstream.Count} ROS# message classes have a twin ({share:P1}).");

        string[] unlisted = differences.Where(pair => pair.Value is not null && !listed.ContainsKey(pair.Key))
            .Select(pair => $"{pair.Key}: {pair.Value}").ToArray();
        string[] stale = listed.Keys.Where(key => !differences.TryGetValue(key, out string? difference) || difference is null).ToArray();
        foreach (string line in differences.Where(pair => pair.Value is not null).Select(pair => $"{pair.Key}: {pair.Value}"))
        {
            output.WriteLine(line);
        }

        // Not part of being a twin (code compiles against names and types), but worth seeing: where
        // RosMessageName differs, not-twins.md says which of the two rosbridge understands.
        foreach (UpstreamClass twin in upstream.Where(c => differences[c.Key] is null))
        {
            string? ours = Assemblies[twin.Dialect].GetType(twin.Namespace + "." + twin.Name)!.GetField("RosMessageName")?.GetRawConstantValue() as string;
            if (ours != twin.RosMessageName)
            {
                output.WriteLine($"RosMessageName {twin.Key}: ROS# {twin.RosMessageName}, ours {ours}");
            }
        }

        Assert.True(upstream.Count == 873, $"The data file has {upstream.Count} classes; ROS# @ the recorded commit has 873.");
        Assert.True(
            unlisted.Length == 0 && stale.Length == 0,
            $"Not twins and not listed in not-twins.md:\n{string.Join("\n", unlisted)}\nListed in not-twins.md but twins now (or not ROS# classes): remove them:\n{string.Join("\n", stale)}");
        Assert.True(share >= Required, $"{twins} of {upstream.Count} ({share:P1}) have a twin; at least {Required:P0} must.");
    }

    [Fact]
    public void A_class_that_differs_in_one_field_type_is_not_a_twin()
    {
        // The comparison itself: Header's stamp typed as ROS 2's Time is no twin of ROS 1's Header.
        var header = new UpstreamClass("ros1", "RosSharp.RosBridgeClient.MessageTypes.Std", "Header", "std_msgs/Header",
            new[] { ("seq", "uint"), ("stamp", "RosSharp.RosBridgeClient.MessageTypes.BuiltinInterfaces.Time"), ("frame_id", "string") },
            Array.Empty<(string, string)>(),
            new[] { "()" });
        Assert.Contains("stamp", Difference(header), StringComparison.Ordinal);
        Assert.Null(Difference(header with { Fields = new[] { ("seq", "uint"), ("stamp", "RosSharp.RosBridgeClient.MessageTypes.Std.Time"), ("frame_id", "string") } }));
    }

    [Fact]
    public void A_class_that_lacks_one_of_RosSharps_constructors_is_not_a_twin()
    {
        var header = new UpstreamClass("ros1", "RosSharp.RosBridgeClient.MessageTypes.Std", "Header", "std_msgs/Header",
            new[] { ("seq", "uint"), ("stamp", "RosSharp.RosBridgeClient.MessageTypes.Std.Time"), ("frame_id", "string") },
            Array.Empty<(string, string)>(),
            new[] { "()", "(uint,RosSharp.RosBridgeClient.MessageTypes.Std.Time,string)" });
        Assert.Null(Difference(header));
        Assert.Contains("no constructor (string,uint)", Difference(header with { Constructors = new[] { "()", "(string,uint)" } }), StringComparison.Ordinal);
    }

    /// <summary>Why ours is no twin of <paramref name="upstream"/>, or <c>null</c> when it is.</summary>
    private static string? Difference(UpstreamClass upstream)
    {
        Type? ours = Assemblies[upstream.Dialect].GetType(upstream.Namespace + "." + upstream.Name);
        if (ours is null)
        {
            return "no class of that namespace and name";
        }

        var problems = new List<string>();
        Compare("field", upstream.Fields, Members(ours), problems, ordered: true);
        Compare("constant", upstream.Constants, Constants(ours), problems, ordered: false);
        HashSet<string> constructors = Constructors(ours);
        problems.AddRange(upstream.Constructors.Where(c => !constructors.Contains(c)).Select(c => $"no constructor {c}"));
        return problems.Count == 0 ? null : string.Join("; ", problems);
    }

    private static void Compare(string what, IReadOnlyList<(string Name, string Type)> theirs, IReadOnlyList<(string Name, string Type)> ours, List<string> problems, bool ordered)
    {
        var mine = ours.ToDictionary(member => member.Name, member => member.Type, StringComparer.Ordinal);
        foreach ((string name, string type) in theirs)
        {
            if (!mine.TryGetValue(name, out string? ourType))
            {
                problems.Add($"no {what} {name} ({type})");
            }
            else if (ourType != type)
            {
                problems.Add($"{what} {name}: ROS# {type}, ours {ourType}");
            }
        }

        var theirNames = new HashSet<string>(theirs.Select(member => member.Name), StringComparer.Ordinal);
        problems.AddRange(ours.Where(member => !theirNames.Contains(member.Name)).Select(member => $"our {what} {member.Name} ({member.Type}) is not ROS#'s"));
        if (ordered && problems.Count == 0 && !theirs.Select(m => m.Name).SequenceEqual(ours.Select(m => m.Name), StringComparer.Ordinal))
        {
            problems.Add($"{what}s in another order: ROS# {string.Join(", ", theirs.Select(m => m.Name))}; ours {string.Join(", ", ours.Select(m => m.Name))}");
        }
    }

    /// <summary>Public instance properties and fields, the base class's first, each class's in declaration order.</summary>
    private static List<(string Name, string Type)> Members(Type type)
    {
        var chain = new List<Type>();
        for (Type? t = type; t is not null && t != typeof(object); t = t.BaseType)
        {
            chain.Insert(0, t);
        }

        const BindingFlags Declared = BindingFlags.Public | BindingFlags.Instance | BindingFlags.DeclaredOnly;
        return chain.SelectMany(t => t.GetProperties(Declared).Cast<MemberInfo>().Concat(t.GetFields(Declared))
                .OrderBy(member => member.MetadataToken)
                .Select(member => (member.Name, TypeName(member is PropertyInfo p ? p.PropertyType : ((FieldInfo)member).FieldType))))
            .ToList();
    }

    /// <summary>The public constructors' parameter types, as the data file writes them: <c>(int,string)</c>.</summary>
    private static HashSet<string> Constructors(Type type) =>
        type.GetConstructors(BindingFlags.Public | BindingFlags.Instance)
            .Select(constructor => "(" + string.Join(",", constructor.GetParameters().Select(p => TypeName(p.ParameterType))) + ")")
            .ToHashSet(StringComparer.Ordinal);

    private static List<(string Name, string Type)> Constants(Type type) =>
        type.GetFields(BindingFlags.Public | BindingFlags.Static)
            .Where(field => field.IsLiteral && field.Name != "RosMessageName")
            .Select(field => (field.Name, TypeName(field.FieldType)))
            .ToList();

    private static string TypeName(Type type) =>
        type.IsArray ? TypeName(type.GetElementType()!) + "[]"
        : Keywords.TryGetValue(type, out string? keyword) ? keyword
        : type.FullName!;

    private static IReadOnlyList<UpstreamClass> ReadUpstream()
    {
        static (string, string)[] Pairs(string text) => text.Length == 0
            ? Array.Empty<(string, string)>()
            : text.Split(';').Select(pair => pair.Split(':')).Select(parts => (parts[0], parts[1])).ToArray();

        return File.ReadLines(SourceTree.PathOf("Tests", "RosSharpUpstream", "message-classes.tsv"))
            .Where(line => !line.StartsWith('#'))
            .Skip(1)
            .Select(line => line.Split('\t'))
            .Select(cells => new UpstreamClass(cells[0], cells[1], cells[2], cells[3], Pairs(cells[4]), Pairs(cells[5]), cells[6].Length == 0 ? Array.Empty<string>() : cells[6].Split(';')))
            .ToList();
    }

    /// <summary>The classes not-twins.md lists, each <c>- `dialect Namespace.Class`</c> at the start of a line.</summary>
    private static Dictionary<string, string> ReadListed()
    {
        var listed = new Dictionary<string, string>(StringComparer.Ordinal);
        foreach (string line in File.ReadLines(SourceTree.PathOf("Tests", "RosSharpUpstream", "not-twins.md")))
        {
            Match match = Listed.Match(line);
            if (match.Success)
            {
                string key = match.Groups[1].Value + " " + match.Groups[2].Value;
                Assert.True(listed.TryAdd(key, line), $"not-twins.md lists {key} twice.");
            }
        }

        return listed;
    }

    /// <summary>One ROS# class: its dialect, namespace, name, RosMessageName, fields and constants (name and normalised type), and constructors (parameter types).</summary>
    private sealed record UpstreamClass(string Dialect, string Namespace, string Name, string RosMessageName, IReadOnlyList<(string Name, string Type)> Fields, IReadOnlyList<(string Name, string Type)> Constants, IReadOnlyList<string> Constructors)
    {
        public string Key => $"{Dialect} {Namespace}.{Name}";
    }
}

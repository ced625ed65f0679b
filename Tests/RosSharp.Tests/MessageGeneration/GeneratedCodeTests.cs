namespace RosSharp.Tests.MessageGeneration;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using System.Text;
using System.Threading.Tasks;
using RosSharp.MessageGeneration;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>The emitted code compiled against the real RosBridgeClient and MessageTypes assemblies, then used.</summary>
[TestKind(Kind.Unit)]
public class GeneratedCodeTests
{
    private const string Space = "RosSharp.RosBridgeClient.MessageTypes.";

    private static readonly Lazy<Assembly> Ros2 = new(() => GeneratedAssembly.Compile(
        "Ros2Generated",
        Definitions.Parse("Point.msg", Definitions.Ros2Point, RosDialect.Ros2, "geometry_msgs"),
        Definitions.Parse("Inner.msg", Definitions.Ros2Inner, RosDialect.Ros2),
        Definitions.Parse("Tricky.msg", Definitions.Ros2Tricky, RosDialect.Ros2),
        Definitions.Parse("Trigger.srv", Definitions.Trigger, RosDialect.Ros2, "std_srvs"),
        Definitions.Parse("Fibonacci.action", Definitions.Ros2Fibonacci, RosDialect.Ros2, "action_tutorials_interfaces")));

    private static readonly Lazy<Assembly> Ros1 = new(() => GeneratedAssembly.Compile(
        "Ros1Generated",
        Definitions.Parse("Point.msg", Definitions.Ros2Point, RosDialect.Ros1, "geometry_msgs"),
        Definitions.Parse("Tricky.msg", Definitions.Ros1Tricky, RosDialect.Ros1),
        Definitions.Parse("AddTwoInts.srv", Definitions.Ros1AddTwoInts, RosDialect.Ros1),
        Definitions.Parse("Fibonacci.action", Definitions.Ros1Fibonacci, RosDialect.Ros1, "actionlib_tutorials")));

    [Fact(Timeout = 120_000)]
    public async Task The_default_constructor_fills_defaults_fixed_arrays_and_nested_messages()
    {
        object tricky = await CreateAsync(Ros2, "RossharpTest.Tricky");

        Assert.Equal(5, Get(tricky, "x"));
        Assert.Equal("hi", Get(tricky, "s"));
        Assert.Equal(new[] { 1, 2 }, Get(tricky, "a"));
        Assert.Equal(new[] { "x, y", "z" }, Get(tricky, "names"));
        Assert.Empty((int[])Get(tricky, "bounded")!);
        Assert.Equal(new double[9], Get(tricky, "matrix"));
        Assert.Equal("", Get(tricky, "short_text"));
        Assert.All(((Array)Get(tricky, "inners")!).Cast<object?>(), inner => Assert.NotNull(inner));
        Assert.Equal(2, ((Array)Get(tricky, "inners")!).Length);
        Assert.NotNull(Get(tricky, "position"));
        Assert.IsType<ros2::RosSharp.RosBridgeClient.MessageTypes.BuiltinInterfaces.Time>(Get(tricky, "stamp"));
        Assert.Equal("a # b", tricky.GetType().GetField("GREETING")!.GetRawConstantValue());
        Assert.Equal(0.5f, tricky.GetType().GetField("RATIO")!.GetRawConstantValue());
        Assert.Equal("rossharp_test_msgs/msg/Tricky", Message.GetRosMessageName(tricky.GetType()));

        object ros1 = await CreateAsync(Ros1, "RossharpTest.Tricky");
        Assert.IsType<RosSharp.RosBridgeClient.MessageTypes.Std.Header>(Get(ros1, "header"));
        Assert.IsType<RosSharp.RosBridgeClient.MessageTypes.Std.Duration>(Get(ros1, "timeout"));
        Assert.Equal("\"a # b\"", ros1.GetType().GetField("FOO")!.GetRawConstantValue());
    }

    [Fact(Timeout = 120_000)]
    public async Task Constants_keep_their_values_at_the_ends_of_their_ranges()
    {
        Type tricky = (await CreateAsync(Ros2, "RossharpTest.Tricky")).GetType();

        Assert.Equal(ulong.MaxValue, tricky.GetField("BIG")!.GetRawConstantValue());
        Assert.Equal(long.MinValue, tricky.GetField("SMALL")!.GetRawConstantValue());
        Assert.Equal("tab\there \"q\"", tricky.GetField("ESCAPED")!.GetRawConstantValue());
        Assert.Equal(new[] { 0.5f, -1f }, Get(Activator.CreateInstance(tricky)!, "pair"));
    }

    [Fact(Timeout = 120_000)]
    public async Task A_package_can_be_given_its_own_namespace_while_standard_ones_keep_ROS_sharp_namespaces()
    {
        var options = new CSharpEmitterOptions { PackageNamespaces = new Dictionary<string, string> { [Definitions.Package] = "My.Robot.Messages" } };
        InterfaceDefinition stamped = Definitions.Parse("Stamped.msg", "std_msgs/Header header\nstd_msgs/String text", RosDialect.Ros2);

        Assembly compiled = await Task.Run(() => GeneratedAssembly.Compile("OwnNamespaces", options, stamped));

        Type type = compiled.GetType("My.Robot.Messages.Stamped", throwOnError: true)!;
        Assert.Equal(typeof(ros2::RosSharp.RosBridgeClient.MessageTypes.Std.Header), type.GetProperty("header")!.PropertyType);
        Assert.Equal(typeof(ros2::RosSharp.RosBridgeClient.MessageTypes.Std.String), type.GetProperty("text")!.PropertyType);
    }

    [Fact(Timeout = 120_000)]
    public async Task The_constructor_of_all_fields_sets_each_in_order()
    {
        Type response = (await CreateAsync(Ros1, "RossharpTest.AddTwoIntsResponse")).GetType();
        Type request = (await CreateAsync(Ros1, "RossharpTest.AddTwoIntsRequest")).GetType();

        object made = Activator.CreateInstance(request, 3L, 4L)!;
        Assert.Equal((3L, 4L), ((long)Get(made, "a")!, (long)Get(made, "b")!));
        Assert.Equal("rossharp_test_msgs/AddTwoInts", Message.GetRosMessageName(response));
        Assert.Single(response.GetConstructors(), constructor => constructor.GetParameters().Length == 1);
    }

    [Theory(Timeout = 120_000)]
    [InlineData("ros2")]
    [InlineData("ros1")]
    public async Task A_generated_message_round_trips_through_both_serializers_to_the_same_JSON(string dialect)
    {
        object message = await CreateAsync(dialect == "ros2" ? Ros2 : Ros1, "RossharpTest.Tricky");
        Set(Get(message, "position")!, "x", 1.5);
        Set(message, "letter", (byte)200);
        if (dialect == "ros2")
        {
            Set(message, "x", 7);
            Set(message, "s", "h\u00e9llo \"q\" # not a comment");
            Set(message, "a", new[] { 3, -4 });
            Set(message, "bounded", new[] { 1, 2, 3 });
            Set(message, "data", new byte[] { 1, 2, 255 });
            Set(message, "class", 9);
            Set(message, "raw", (sbyte)-3);
            Set(message, "wide", "\u6f22\u5b57");
            Set(((Array)Get(message, "inners")!).GetValue(1)!, "value", 2.5);
            Set(Get(message, "stamp")!, "sec", 3);
        }
        else
        {
            Set(Get(message, "header")!, "frame_id", "map");
            Set(Get(message, "header")!, "seq", 4u);
            Set(Get(message, "timeout")!, "secs", 2);
            Set(message, "small", (sbyte)-3);
            ((double[])Get(message, "covariance")!)[8] = 0.25;
        }

        string microsoft = Encoding.UTF8.GetString(MicrosoftSerializer.Instance.Serialize(message));
        string newtonsoft = Encoding.UTF8.GetString(NewtonsoftSerializer.Instance.Serialize(message));

        Assert.Equal(microsoft, newtonsoft);
        Assert.Contains("\"letter\":200", microsoft, StringComparison.Ordinal);
        Assert.Contains("\"position\":{\"x\":1.5,\"y\":0", microsoft, StringComparison.Ordinal);
        if (dialect == "ros2")
        {
            // The keyword field carries its ROS name; uint8[] goes as base64, as rosbridge sends it.
            Assert.Contains("\"class\":9", microsoft, StringComparison.Ordinal);
            Assert.Contains("\"data\":\"AQL/\"", microsoft, StringComparison.Ordinal);
        }
        else
        {
            Assert.Contains("\"header\":{\"seq\":4,\"stamp\":{\"secs\":0,\"nsecs\":0},\"frame_id\":\"map\"}", microsoft, StringComparison.Ordinal);
        }

        foreach (ISerializer serializer in new ISerializer[] { MicrosoftSerializer.Instance, NewtonsoftSerializer.Instance })
        {
            MethodInfo deserialize = typeof(ISerializer).GetMethod(nameof(ISerializer.Deserialize))!.MakeGenericMethod(message.GetType());
            object back = deserialize.Invoke(serializer, new object[] { new ReadOnlyMemory<byte>(Encoding.UTF8.GetBytes(microsoft)) })!;
            Assert.Equal(microsoft, Encoding.UTF8.GetString(MicrosoftSerializer.Instance.Serialize(back)));
            Assert.Equal(microsoft, Encoding.UTF8.GetString(NewtonsoftSerializer.Instance.Serialize(back)));
        }
    }

    [Theory(Timeout = 120_000)]
    [InlineData("ActionlibTutorials", "FibonacciGoal")]
    [InlineData("ActionlibTutorials", "FibonacciResult")]
    [InlineData("ActionlibTutorials", "FibonacciFeedback")]
    [InlineData("ActionlibTutorials", "FibonacciActionGoal")]
    [InlineData("ActionlibTutorials", "FibonacciActionResult")]
    [InlineData("ActionlibTutorials", "FibonacciActionFeedback")]
    [InlineData("ActionlibTutorials", "FibonacciAction")]
    [InlineData("ActionTutorialsInterfaces", "FibonacciGoal")]
    [InlineData("ActionTutorialsInterfaces", "FibonacciResult")]
    [InlineData("ActionTutorialsInterfaces", "FibonacciFeedback")]
    [InlineData("ActionTutorialsInterfaces", "FibonacciActionGoal")]
    [InlineData("ActionTutorialsInterfaces", "FibonacciActionResult")]
    [InlineData("ActionTutorialsInterfaces", "FibonacciActionFeedback")]
    [InlineData("ActionTutorialsInterfaces", "FibonacciAction")]
    public async Task A_Fibonacci_type_generated_here_has_the_members_of_the_shipped_one(string package, string name)
    {
        bool ros1 = package == "ActionlibTutorials";
        Type generated = (await CreateAsync(ros1 ? Ros1 : Ros2, package + "." + name)).GetType();
        Assembly shipped = ros1 ? typeof(RosSharp.RosBridgeClient.MessageTypes.Std.Header).Assembly : typeof(ros2::RosSharp.RosBridgeClient.MessageTypes.Std.Header).Assembly;
        Type written = shipped.GetType(Space + package + "." + name, throwOnError: true)!;

        Assert.NotSame(written.Assembly, generated.Assembly);
        Assert.Equal(MessageShape.Describe(written.BaseType!), MessageShape.Describe(generated.BaseType!));
        Assert.Equal(MessageShape.Members(written), MessageShape.Members(generated));
        Assert.Equal(MessageShape.Json(Activator.CreateInstance(written)!), MessageShape.Json(Activator.CreateInstance(generated)!));
    }

    private static async Task<object> CreateAsync(Lazy<Assembly> assembly, string name)
    {
        // Compiling takes seconds; off the test thread, so the timeout holds.
        Assembly compiled = await Task.Run(() => assembly.Value);
        return Activator.CreateInstance(compiled.GetType(Space + name, throwOnError: true)!)!;
    }

    private static object? Get(object message, string property) => Property(message, property).GetValue(message);

    private static void Set(object message, string property, object value) => Property(message, property).SetValue(message, value);

    private static PropertyInfo Property(object message, string property) =>
        message.GetType().GetProperty(property) ?? throw new ArgumentException($"{message.GetType().Name} has no {property}.");
}

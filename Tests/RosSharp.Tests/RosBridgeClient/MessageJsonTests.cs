namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Text;
using RosSharp.RosBridgeClient;
using M = RosSharp.RosBridgeClient.MessageTypes;
using M2 = ros2::RosSharp.RosBridgeClient.MessageTypes;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;

/// <summary>
/// Every message class in MessageTypes, found by reflection so a new one cannot be forgotten:
/// its golden JSON (field names and order as ROS defines them, ROS 1 and ROS 2 time and header
/// shapes), the same bytes from both serializers, and each serializer reading the other's JSON.
/// </summary>
[TestKind(Kind.Unit)]
public class MessageJsonTests
{
    /// <summary>The JSON literal of <see cref="SampleMessages.Text"/>: non-ASCII characters travel as UTF-8, unescaped.</summary>
    private const string S = "\"héllo wörld ✓ 日本語 🤖\"";

    /// <summary>What <see cref="SampleMessages.Create"/> of each type must become; § stands for <see cref="S"/>.</summary>
    private static readonly Dictionary<Type, string> Golden = new Dictionary<Type, string>
    {
        [typeof(M2.Action.CancelGoalRequest)] = """{"goal_info":{"goal_id":{"uuid":"AAF/gP7/"},"stamp":{"sec":-2147483648,"nanosec":4294967295}}}""",
        [typeof(M2.Action.CancelGoalResponse)] = """{"return_code":-128,"goals_canceling":[{"goal_id":{"uuid":"AAF/gP7/"},"stamp":{"sec":-2147483648,"nanosec":4294967295}},{"goal_id":{"uuid":"AAAAAAAAAAAAAAAAAAAAAA=="},"stamp":{"sec":0,"nanosec":0}}]}""",
        [typeof(M2.Action.GoalInfo)] = """{"goal_id":{"uuid":"AAF/gP7/"},"stamp":{"sec":-2147483648,"nanosec":4294967295}}""",
        [typeof(M2.Action.GoalStatus)] = """{"goal_info":{"goal_id":{"uuid":"AAF/gP7/"},"stamp":{"sec":-2147483648,"nanosec":4294967295}},"status":-128}""",
        [typeof(M2.Action.GoalStatusArray)] = """{"status_list":[{"goal_info":{"goal_id":{"uuid":"AAF/gP7/"},"stamp":{"sec":-2147483648,"nanosec":4294967295}},"status":-128},{"goal_info":{"goal_id":{"uuid":"AAAAAAAAAAAAAAAAAAAAAA=="},"stamp":{"sec":0,"nanosec":0}},"status":0}]}""",
        [typeof(M2.ActionTutorialsInterfaces.FibonacciAction)] = """{"action_goal":{"header":{"stamp":{"sec":-2147483648,"nanosec":4294967295},"frame_id":§},"goalInfo":{"goal_id":{"uuid":"AAF/gP7/"},"stamp":{"sec":-2147483648,"nanosec":4294967295}},"args":{"order":-2147483648},"id":§,"action":§,"action_type":§,"feedback":false,"fragment_size":-2147483648,"compression":§},"action_result":{"header":{"stamp":{"sec":-2147483648,"nanosec":4294967295},"frame_id":§},"action":§,"values":{"sequence":[-2147483648,-1,0,2147483647]},"status":-128,"goalStatus":{"goal_info":{"goal_id":{"uuid":"AAF/gP7/"},"stamp":{"sec":-2147483648,"nanosec":4294967295}},"status":-128},"result":true,"id":§},"action_feedback":{"header":{"stamp":{"sec":-2147483648,"nanosec":4294967295},"frame_id":§},"values":{"partial_sequence":[-2147483648,-1,0,2147483647]},"id":§,"action":§}}""",
        [typeof(M2.ActionTutorialsInterfaces.FibonacciActionFeedback)] = """{"header":{"stamp":{"sec":-2147483648,"nanosec":4294967295},"frame_id":§},"values":{"partial_sequence":[-2147483648,-1,0,2147483647]},"id":§,"action":§}""",
        [typeof(M2.ActionTutorialsInterfaces.FibonacciActionGoal)] = """{"header":{"stamp":{"sec":-2147483648,"nanosec":4294967295},"frame_id":§},"goalInfo":{"goal_id":{"uuid":"AAF/gP7/"},"stamp":{"sec":-2147483648,"nanosec":4294967295}},"args":{"order":-2147483648},"id":§,"action":§,"action_type":§,"feedback":false,"fragment_size":-2147483648,"compression":§}""",
        [typeof(M2.ActionTutorialsInterfaces.FibonacciActionResult)] = """{"header":{"stamp":{"sec":-2147483648,"nanosec":4294967295},"frame_id":§},"action":§,"values":{"sequence":[-2147483648,-1,0,2147483647]},"status":-128,"goalStatus":{"goal_info":{"goal_id":{"uuid":"AAF/gP7/"},"stamp":{"sec":-2147483648,"nanosec":4294967295}},"status":-128},"result":true,"id":§}""",
        [typeof(M2.ActionTutorialsInterfaces.FibonacciFeedback)] = """{"partial_sequence":[-2147483648,-1,0,2147483647]}""",
        [typeof(M2.ActionTutorialsInterfaces.FibonacciGoal)] = """{"order":-2147483648}""",
        [typeof(M2.ActionTutorialsInterfaces.FibonacciResult)] = """{"sequence":[-2147483648,-1,0,2147483647]}""",
        [typeof(M.Actionlib.GoalID)] = """{"stamp":{"secs":4294967295,"nsecs":4294967295},"id":§}""",
        [typeof(M.Actionlib.GoalStatus)] = """{"goal_id":{"stamp":{"secs":4294967295,"nsecs":4294967295},"id":§},"status":255,"text":§}""",
        [typeof(M.Actionlib.GoalStatusArray)] = """{"header":{"seq":4294967295,"stamp":{"secs":4294967295,"nsecs":4294967295},"frame_id":§},"status_list":[{"goal_id":{"stamp":{"secs":4294967295,"nsecs":4294967295},"id":§},"status":255,"text":§},{"goal_id":{"stamp":{"secs":0,"nsecs":0},"id":""},"status":0,"text":""}]}""",
        [typeof(M.ActionlibTutorials.FibonacciAction)] = """{"action_goal":{"header":{"seq":4294967295,"stamp":{"secs":4294967295,"nsecs":4294967295},"frame_id":§},"goal_id":{"stamp":{"secs":4294967295,"nsecs":4294967295},"id":§},"goal":{"order":-2147483648}},"action_result":{"header":{"seq":4294967295,"stamp":{"secs":4294967295,"nsecs":4294967295},"frame_id":§},"status":{"goal_id":{"stamp":{"secs":4294967295,"nsecs":4294967295},"id":§},"status":255,"text":§},"result":{"sequence":[-2147483648,-1,0,2147483647]}},"action_feedback":{"header":{"seq":4294967295,"stamp":{"secs":4294967295,"nsecs":4294967295},"frame_id":§},"status":{"goal_id":{"stamp":{"secs":4294967295,"nsecs":4294967295},"id":§},"status":255,"text":§},"feedback":{"sequence":[-2147483648,-1,0,2147483647]}}}""",
        [typeof(M.ActionlibTutorials.FibonacciActionFeedback)] = """{"header":{"seq":4294967295,"stamp":{"secs":4294967295,"nsecs":4294967295},"frame_id":§},"status":{"goal_id":{"stamp":{"secs":4294967295,"nsecs":4294967295},"id":§},"status":255,"text":§},"feedback":{"sequence":[-2147483648,-1,0,2147483647]}}""",
        [typeof(M.ActionlibTutorials.FibonacciActionGoal)] = """{"header":{"seq":4294967295,"stamp":{"secs":4294967295,"nsecs":4294967295},"frame_id":§},"goal_id":{"stamp":{"secs":4294967295,"nsecs":4294967295},"id":§},"goal":{"order":-2147483648}}""",
        [typeof(M.ActionlibTutorials.FibonacciActionResult)] = """{"header":{"seq":4294967295,"stamp":{"secs":4294967295,"nsecs":4294967295},"frame_id":§},"status":{"goal_id":{"stamp":{"secs":4294967295,"nsecs":4294967295},"id":§},"status":255,"text":§},"result":{"sequence":[-2147483648,-1,0,2147483647]}}""",
        [typeof(M.ActionlibTutorials.FibonacciFeedback)] = """{"sequence":[-2147483648,-1,0,2147483647]}""",
        [typeof(M.ActionlibTutorials.FibonacciGoal)] = """{"order":-2147483648}""",
        [typeof(M.ActionlibTutorials.FibonacciResult)] = """{"sequence":[-2147483648,-1,0,2147483647]}""",
        [typeof(M2.BuiltinInterfaces.Duration)] = """{"sec":-2147483648,"nanosec":4294967295}""",
        [typeof(M2.BuiltinInterfaces.Time)] = """{"sec":-2147483648,"nanosec":4294967295}""",
        [typeof(M2.Sensor.Image)] = """{"header":{"stamp":{"sec":-2147483648,"nanosec":4294967295},"frame_id":§},"height":4294967295,"width":4294967295,"encoding":§,"is_bigendian":255,"step":4294967295,"data":"AAF/gP7/"}""",
        [typeof(M2.Std.Header)] = """{"stamp":{"sec":-2147483648,"nanosec":4294967295},"frame_id":§}""",
        [typeof(M2.Std.String)] = """{"data":§}""",
        [typeof(M2.Rosapi.GetActionServersRequest)] = """{}""",
        [typeof(M2.Rosapi.GetActionServersResponse)] = """{"action_servers":[§,"","/a/b"]}""",
        [typeof(M.Sensor.Image)] = """{"header":{"seq":4294967295,"stamp":{"secs":4294967295,"nsecs":4294967295},"frame_id":§},"height":4294967295,"width":4294967295,"encoding":§,"is_bigendian":255,"step":4294967295,"data":"AAF/gP7/"}""",
        [typeof(M.Std.Duration)] = """{"secs":-2147483648,"nsecs":-2147483648}""",
        [typeof(M.Std.Header)] = """{"seq":4294967295,"stamp":{"secs":4294967295,"nsecs":4294967295},"frame_id":§}""",
        [typeof(M.Std.Int32)] = """{"data":-2147483648}""",
        [typeof(M.Std.String)] = """{"data":§}""",
        [typeof(M.Std.Time)] = """{"secs":4294967295,"nsecs":4294967295}""",
        [typeof(M2.UniqueIdentifier.UUID)] = """{"uuid":"AAF/gP7/"}""",
    }.ToDictionary(entry => entry.Key, entry => entry.Value.Replace("§", S, StringComparison.Ordinal));

    public static TheoryData<string> MessageTypeNames()
    {
        var data = new TheoryData<string>();
        foreach (Type type in AllMessageTypes())
        {
            data.Add(ShortName(type));
        }

        return data;
    }

    public static TheoryData<string, string> SerializerAndMessageTypeNames()
    {
        var data = new TheoryData<string, string>();
        foreach (string serializer in SerializerCases.Names)
        {
            foreach (Type type in AllMessageTypes())
            {
                data.Add(serializer, ShortName(type));
            }
        }

        return data;
    }

    public static TheoryData<string, string> SerializerAndGoldenTypeNames()
    {
        var data = new TheoryData<string, string>();
        foreach (string serializer in SerializerCases.Names)
        {
            foreach (Type type in Golden.Keys.OrderBy(ShortName, StringComparer.Ordinal))
            {
                data.Add(serializer, ShortName(type));
            }
        }

        return data;
    }

    [Fact]
    public void Both_dialects_generated_assemblies_hold_every_vendored_message()
    {
        // Every class is generated: one per .msg, two per .srv (four in ROS 2: also <Name>_Request and
        // <Name>_Response, ROS 2's names that ROS# has classes for too), seven per .action (goal, result,
        // feedback and the four wrappers), less what the projects leave out (ROS 1's std_msgs Time
        // and Duration, hand-written instead; ROS 2's actionlib_msgs). The goldens pin the wire shape
        // of the standard types the engine and samples use; every type is held to the round trips below.
        int Classes(string dialect, int perService, params string[] leftOut)
        {
            string[] files = Directory.GetFiles(RosSharp.Tests.Packaging.SourceTree.PathOf("MessageTypes", "Definitions", dialect), "*.*", SearchOption.AllDirectories)
                .Where(file => !leftOut.Any(part => file.Replace('\\', '/').Contains(part, StringComparison.Ordinal)))
                .ToArray();
            return files.Count(file => file.EndsWith(".msg", StringComparison.Ordinal))
                + (perService * files.Count(file => file.EndsWith(".srv", StringComparison.Ordinal)))
                + (7 * files.Count(file => file.EndsWith(".action", StringComparison.Ordinal)));
        }

        int expected = Classes("ros1", 2, "std_msgs/msg/Time.msg", "std_msgs/msg/Duration.msg") + 2 + Classes("ros2", 4, "/actionlib_msgs/");
        Assert.Equal(expected, AllMessageTypes().Count());
        Assert.All(Golden.Keys, type => Assert.Contains(type, AllMessageTypes()));
    }

    [Theory]
    [MemberData(nameof(SerializerAndGoldenTypeNames))]
    public void Each_golden_message_type_is_written_exactly_as_its_golden_json(string serializer, string typeName)
    {
        Type type = TypeNamed(typeName);

        string written = Write(SerializerCases.ByName(serializer), SampleMessages.Create(type));

        Assert.Equal(Golden[type], written);
    }

    [Theory]
    [MemberData(nameof(MessageTypeNames))]
    public void Both_serializers_write_byte_identical_json_for_each_message_type(string typeName)
    {
        object message = SampleMessages.Create(TypeNamed(typeName));

        Assert.Equal(MicrosoftSerializer.Instance.Serialize(message), NewtonsoftSerializer.Instance.Serialize(message));
    }

    [Theory]
    [MemberData(nameof(SerializerAndMessageTypeNames))]
    public void Each_serializer_reads_what_the_other_writes_for_each_message_type(string writerName, string typeName)
    {
        Type type = TypeNamed(typeName);
        ISerializer writer = SerializerCases.ByName(writerName);
        ISerializer reader = SerializerCases.Other(writerName);
        string json = Write(writer, SampleMessages.Create(type));
        string envelope = "{\"op\":\"publish\",\"topic\":\"/t\",\"msg\":" + json + "}";

        object direct = Deserialize(reader, type, json);
        object fromPayload = typeof(MessagePayload).GetMethod(nameof(MessagePayload.Deserialize))!
            .MakeGenericMethod(type)
            .Invoke(reader.Parse(Encoding.UTF8.GetBytes(envelope)).GetPayload("msg"), null)!;

        Assert.IsType(type, direct);
        Assert.Equal(json, Write(writer, direct));
        Assert.Equal(json, Write(writer, fromPayload));
        // A message with values reads back the sample, not its defaults; one without (a request
        // that takes no arguments, a result that is an empty message) has nothing to tell apart.
        if (SampleMessages.HasValues(type))
        {
            Assert.NotEqual(Write(writer, Activator.CreateInstance(type)!), Write(writer, direct));
        }
    }

    internal static object Deserialize(ISerializer serializer, Type type, string json)
    {
        try
        {
            return typeof(ISerializer).GetMethod(nameof(ISerializer.Deserialize))!
                .MakeGenericMethod(type)
                .Invoke(serializer, new object[] { (ReadOnlyMemory<byte>)Encoding.UTF8.GetBytes(json) })!;
        }
        catch (TargetInvocationException e) when (e.InnerException is not null)
        {
            throw e.InnerException;
        }
    }

    private static string Write(ISerializer serializer, object value) => Encoding.UTF8.GetString(serializer.Serialize(value));

    private static readonly Lazy<Dictionary<string, Type>> Types = new(() => SampleMessages.ConcreteMessageTypes(typeof(M.Std.Header).Assembly)
        .Concat(SampleMessages.ConcreteMessageTypes(typeof(M2.Std.Header).Assembly))
        .ToDictionary(ShortName));

    private static IEnumerable<Type> AllMessageTypes() => Types.Value.Values;

    internal static Type TypeNamed(string name) => Types.Value[name];

    /// <summary>The dialect and the name below the MessageTypes namespace (<c>Ros1 Std.String</c>), short enough for a test's display name.</summary>
    private static string ShortName(Type type) =>
        (type.Assembly == typeof(M.Std.Header).Assembly ? "Ros1 " : "Ros2 ") + type.FullName!.Substring(typeof(M.Std.String).Namespace!.Length - "Std".Length);
}

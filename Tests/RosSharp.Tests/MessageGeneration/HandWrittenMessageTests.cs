namespace RosSharp.Tests.MessageGeneration;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using System.Threading.Tasks;
using RosSharp.MessageGeneration;
using RosSharp.RosBridgeClient.MessageTypes.Std;
using Xunit;

/// <summary>
/// The standard messages RosSharp.MessageTypes writes by hand, generated from their ROS
/// definitions, have the same members, types and constants: generating them instead loses nothing.
/// </summary>
public class HandWrittenMessageTests
{
    private const string Space = "RosSharp.RosBridgeClient.MessageTypes.";

    private static readonly Lazy<Assembly> Ros1 = new(() => GeneratedAssembly.Compile(
        "Ros1Standard",
        Parse("std_msgs", "Header.msg", "uint32 seq\ntime stamp\nstring frame_id", RosDialect.Ros1),
        Parse("actionlib_msgs", "GoalID.msg", "# When the goal was requested.\ntime stamp\n\n# Unique among goals.\nstring id", RosDialect.Ros1),
        Parse("actionlib_msgs", "GoalStatus.msg", """
            GoalID goal_id
            uint8 status
            uint8 PENDING         = 0   # The goal has yet to be processed by the action server
            uint8 ACTIVE          = 1   # The goal is currently being processed by the action server
            uint8 PREEMPTED       = 2
            uint8 SUCCEEDED       = 3
            uint8 ABORTED         = 4
            uint8 REJECTED        = 5
            uint8 PREEMPTING      = 6
            uint8 RECALLING       = 7
            uint8 RECALLED        = 8
            uint8 LOST            = 9

            #Allow for the user to associate a string with GoalStatus for debugging
            string text
            """, RosDialect.Ros1),
        Parse("sensor_msgs", "Image.msg", "Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data", RosDialect.Ros1)));

    // RosSharp.MessageTypes keeps ROS 2's std_msgs and sensor_msgs apart from ROS 1's, under Ros2.
    private static readonly CSharpEmitterOptions Ros2Layout = new()
    {
        PackageNamespaces = new Dictionary<string, string> { ["std_msgs"] = Space + "Ros2.Std", ["sensor_msgs"] = Space + "Ros2.Sensor" },
    };

    private static readonly Lazy<Assembly> Ros2 = new(() => GeneratedAssembly.Compile(
        "Ros2Standard",
        Ros2Layout,
        Parse("builtin_interfaces", "Time.msg", "int32 sec\nuint32 nanosec", RosDialect.Ros2),
        Parse("std_msgs", "Header.msg", "builtin_interfaces/Time stamp\nstring frame_id", RosDialect.Ros2),
        Parse("unique_identifier_msgs", "UUID.msg", "uint8[16] uuid", RosDialect.Ros2),
        Parse("action_msgs", "GoalInfo.msg", "unique_identifier_msgs/UUID goal_id\nbuiltin_interfaces/Time stamp", RosDialect.Ros2),
        Parse("action_msgs", "GoalStatus.msg", """
            int8 STATUS_UNKNOWN   = 0
            int8 STATUS_ACCEPTED  = 1
            int8 STATUS_EXECUTING = 2
            int8 STATUS_CANCELING = 3
            int8 STATUS_SUCCEEDED = 4
            int8 STATUS_CANCELED  = 5
            int8 STATUS_ABORTED   = 6
            GoalInfo goal_info
            int8 status
            """, RosDialect.Ros2),
        Parse("sensor_msgs", "Image.msg", "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data", RosDialect.Ros2),
        Parse("rosapi_msgs", "GetActionServers.srv", "---\nstring[] action_servers", RosDialect.Ros2)));

    [Theory(Timeout = 120_000)]
    [InlineData(1, "Std.Header")]
    [InlineData(1, "Actionlib.GoalID")]
    [InlineData(1, "Actionlib.GoalStatus")]
    [InlineData(1, "Sensor.Image")]
    [InlineData(2, "BuiltinInterfaces.Time")]
    [InlineData(2, "Ros2.Std.Header")]
    [InlineData(2, "UniqueIdentifier.UUID")]
    [InlineData(2, "Action.GoalInfo")]
    [InlineData(2, "Action.GoalStatus")]
    [InlineData(2, "Ros2.Sensor.Image")]
    [InlineData(2, "Rosapi.GetActionServersRequest")]
    [InlineData(2, "Rosapi.GetActionServersResponse")]
    public async Task A_generated_standard_message_has_the_members_of_the_hand_written_one(int dialect, string name)
    {
        Assembly compiled = await Task.Run(() => (dialect == 1 ? Ros1 : Ros2).Value);
        Type generated = compiled.GetType(Space + name, throwOnError: true)!;
        Type written = typeof(Header).Assembly.GetType(Space + name, throwOnError: true)!;

        Assert.Equal(MessageShape.Members(written), MessageShape.Members(generated));
        Assert.Equal(
            MessageShape.Json(Activator.CreateInstance(written)!),
            MessageShape.Json(Activator.CreateInstance(generated)!));
    }

    private static InterfaceDefinition Parse(string package, string file, string text, RosDialect dialect) =>
        InterfaceParser.Parse(package, file, text, dialect);
}

namespace RosSharp.Tests.MessageGeneration;

using System.Collections.Generic;
using System.Linq;
using RosSharp.MessageGeneration;
using Xunit;

[TestKind(Kind.Unit)]
public class InterfaceParserTests
{
    private static MessageDefinition Ros2(string text) => Definitions.Parse("Probe.msg", text, RosDialect.Ros2).Messages.Single();

    private static MessageDefinition Ros1(string text) => Definitions.Parse("Probe.msg", text, RosDialect.Ros1).Messages.Single();

    [Fact]
    public void A_message_has_its_ROS_type_name_in_each_dialect()
    {
        InterfaceDefinition ros1 = Definitions.Parse("Probe.msg", "int32 x", RosDialect.Ros1);
        InterfaceDefinition ros2 = Definitions.Parse("Probe.msg", "int32 x", RosDialect.Ros2);

        Assert.Equal((InterfaceKind.Message, "Probe", "rossharp_test_msgs/Probe"), (ros1.Kind, ros1.Name, ros1.RosTypeName));
        Assert.Equal("rossharp_test_msgs/Probe", ros1.Messages.Single().RosMessageName);
        Assert.Equal("rossharp_test_msgs/msg/Probe", ros2.Messages.Single().RosMessageName);
    }

    [Fact]
    public void Comments_document_the_message_and_the_field_below_or_beside_them()
    {
        MessageDefinition message = Ros1("""
            # About the message.

            # Above x.
            int32 x # Beside x.
            # Detached, then a blank line.

            int32 y
            """);

        Assert.Equal("About the message.", message.Comment);
        Assert.Equal("Above x.\nBeside x.", message.Fields[0].Comment);
        Assert.Null(message.Fields[1].Comment);
    }

    [Fact]
    public void Constants_are_read_with_their_types_and_values()
    {
        MessageDefinition message = Ros2("""
            int32 MAX=5
            int8 LOW = -128
            uint64 BIG=18446744073709551615
            float64 PI=3.14159
            bool ON=True
            string NAME="x"
            """);

        Assert.Equal(
            new object[] { 5L, -128L, ulong.MaxValue, 3.14159, true, "x" },
            message.Constants.Select(constant => constant.Value).ToArray());
        Assert.Equal(new[] { "int32", "int8", "uint64", "float64", "bool", "string" }, message.Constants.Select(constant => constant.Type.Name).ToArray());
        Assert.Empty(message.Fields);
    }

    [Fact]
    public void A_hash_inside_a_ROS_2_string_constant_is_not_a_comment()
    {
        ConstantDefinition constant = Ros2("string FOO=\"a # b\" # the comment").Constants.Single();

        Assert.Equal("a # b", constant.Value);
        Assert.Equal("the comment", constant.Comment);
    }

    [Fact]
    public void A_ROS_1_string_constant_is_the_rest_of_its_line_as_genmsg_reads_it()
    {
        ConstantDefinition constant = Ros1("string FOO=\"a # b\" # not a comment either").Constants.Single();

        Assert.Equal("\"a # b\" # not a comment either", constant.Value);
        Assert.Null(constant.Comment);

        MessageDefinition documented = Ros1("# Above FOO.\nstring FOO=x\nint32 y");
        Assert.Equal("Above FOO.", documented.Constants.Single().Comment);
        Assert.Null(documented.Fields.Single().Comment);
    }

    [Fact]
    public void ROS_2_default_values_are_read_for_scalars_strings_and_arrays()
    {
        MessageDefinition message = Ros2("""
            int32 x 5
            string s "hi"
            string t 'it\'s'
            int32[] a [1, 2]
            string[] names ["a, b", 'c']
            float32[2] pair [0.5, -1]
            bool[] none []
            """);

        Assert.Equal(5L, message.Fields[0].DefaultValue);
        Assert.Equal("hi", message.Fields[1].DefaultValue);
        Assert.Equal("it's", message.Fields[2].DefaultValue);
        Assert.Equal(new object[] { 1L, 2L }, (IReadOnlyList<object>)message.Fields[3].DefaultValue!);
        Assert.Equal(new object[] { "a, b", "c" }, (IReadOnlyList<object>)message.Fields[4].DefaultValue!);
        Assert.Equal(new object[] { 0.5, -1.0 }, (IReadOnlyList<object>)message.Fields[5].DefaultValue!);
        Assert.Empty((IReadOnlyList<object>)message.Fields[6].DefaultValue!);
    }

    [Fact]
    public void Arrays_are_unbounded_bounded_or_fixed_and_strings_may_be_bounded()
    {
        MessageDefinition message = Ros2("""
            int32[] any
            int32[<=5] bounded
            float64[9] fixed
            string<=10 short_text
            string<=4[<=2] short_texts
            """);

        Assert.Equal(
            new (ArrayKind, int?, int?)[] { (ArrayKind.Unbounded, null, null), (ArrayKind.Bounded, 5, null), (ArrayKind.Fixed, 9, null), (ArrayKind.None, null, 10), (ArrayKind.Bounded, 2, 4) },
            message.Fields.Select(field => (field.Type.Array, field.Type.ArrayLength, field.Type.StringBound)).ToArray());
        Assert.Equal("string<=4[<=2]", message.Fields[4].Type.ToString());
    }

    [Fact]
    public void ROS_1_time_and_duration_are_primitives_and_Header_is_std_msgs_Header()
    {
        MessageDefinition message = Ros1("""
            Header header
            time stamp
            duration timeout
            """);

        Assert.Equal(new[] { "std_msgs/Header", "time", "duration" }, message.Fields.Select(field => field.Type.ToString()).ToArray());
        Assert.True(message.Fields[1].Type.IsPrimitive);
    }

    [Fact]
    public void ROS_2_time_is_builtin_interfaces_Time_and_a_bare_Header_is_of_the_same_package()
    {
        MessageDefinition message = Ros2("""
            builtin_interfaces/Time stamp
            Header header
            std_msgs/Header std_header
            """);

        Assert.Equal(new[] { "builtin_interfaces/Time", "rossharp_test_msgs/Header", "std_msgs/Header" }, message.Fields.Select(field => field.Type.ToString()).ToArray());
    }

    [Fact]
    public void Byte_char_and_wstring_are_primitives()
    {
        MessageDefinition ros2 = Ros2("""
            byte b
            char c
            wstring w
            """);
        MessageDefinition ros1 = Ros1("""
            byte b
            char c
            """);

        Assert.All(ros2.Fields.Concat(ros1.Fields), field => Assert.True(field.Type.IsPrimitive));
        Assert.Equal(new[] { "byte", "char", "wstring" }, ros2.Fields.Select(field => field.Type.Name).ToArray());
    }

    [Fact]
    public void Nested_types_resolve_bare_names_to_the_same_package()
    {
        MessageDefinition message = Ros1("""
            geometry_msgs/Point position
            Inner inner
            Inner[3] inners
            """);

        Assert.Equal(new[] { "geometry_msgs", "rossharp_test_msgs", "rossharp_test_msgs" }, message.Fields.Select(field => field.Type.Package).ToArray());
        Assert.Equal(new[] { "Point", "Inner", "Inner" }, message.Fields.Select(field => field.Type.Name).ToArray());
    }

    [Fact]
    public void A_service_has_a_request_and_a_response()
    {
        InterfaceDefinition service = Definitions.Parse("AddTwoInts.srv", Definitions.Ros1AddTwoInts, RosDialect.Ros1);
        InterfaceDefinition trigger = Definitions.Parse("Trigger.srv", Definitions.Trigger, RosDialect.Ros2, "std_srvs");

        Assert.Equal(InterfaceKind.Service, service.Kind);
        Assert.Equal(new[] { "AddTwoIntsRequest", "AddTwoIntsResponse" }, service.Messages.Select(message => message.Name).ToArray());
        Assert.Equal(new[] { "a", "b" }, service.Messages[0].Fields.Select(field => field.Name).ToArray());
        Assert.Equal("sum", service.Messages[1].Fields.Single().Name);
        Assert.All(service.Messages, message => Assert.Equal("rossharp_test_msgs/AddTwoInts", message.RosMessageName));
        Assert.Empty(trigger.Messages[0].Fields);
        Assert.Equal("std_srvs/srv/Trigger", trigger.Messages[0].RosMessageName);
        Assert.Equal("indicate successful run of triggered service", trigger.Messages[1].Fields[0].Comment);
    }

    [Fact]
    public void An_action_has_a_goal_a_result_and_a_feedback()
    {
        InterfaceDefinition ros1 = Definitions.Parse("Fibonacci.action", Definitions.Ros1Fibonacci, RosDialect.Ros1, "actionlib_tutorials");
        InterfaceDefinition ros2 = Definitions.Parse("Fibonacci.action", Definitions.Ros2Fibonacci, RosDialect.Ros2, "action_tutorials_interfaces");

        Assert.Equal(new[] { "FibonacciGoal", "FibonacciResult", "FibonacciFeedback" }, ros1.Messages.Select(message => message.Name).ToArray());
        Assert.Equal(new[] { "actionlib_tutorials/FibonacciGoal", "actionlib_tutorials/FibonacciResult", "actionlib_tutorials/FibonacciFeedback" }, ros1.Messages.Select(message => message.RosMessageName).ToArray());
        Assert.Equal("action_tutorials_interfaces/action/Fibonacci", ros2.RosTypeName);
        Assert.Equal("action_tutorials_interfaces/action/FibonacciFeedback", ros2.Messages[2].RosMessageName);
        Assert.Equal("partial_sequence", ros2.Messages[2].Fields.Single().Name);
    }

    [Fact]
    public void A_ROS_1_separator_may_carry_a_comment_as_genmsg_allows_and_a_Windows_path_names_the_file()
    {
        InterfaceDefinition service = InterfaceParser.Parse("rossharp_test_msgs", @"srv\Probe.srv", "int32 a\n--- # response\nint32 b", RosDialect.Ros1);

        Assert.Equal("Probe", service.Name);
        Assert.Equal("b", service.Messages[1].Fields.Single().Name);
        Assert.Throws<MessageDefinitionException>(() => InterfaceParser.Parse("rossharp_test_msgs", "Probe.srv", "int32 a\n--- # response\nint32 b", RosDialect.Ros2));
    }

    [Fact]
    public void Windows_line_endings_read_as_any_other()
    {
        MessageDefinition message = Ros2("int32 x 5\r\nstring s \"a\"\r\n");

        Assert.Equal(new object?[] { 5L, "a" }, message.Fields.Select(field => field.DefaultValue).ToArray());
    }
}

namespace RosSharp.Tests.MessageGeneration;

using System;
using RosSharp.MessageGeneration;
using Xunit;

/// <summary>Each kind of bad definition is refused with the file, the line and what is wrong.</summary>
[TestKind(Kind.Unit)]
public class InterfaceParserErrorTests
{
    public static TheoryData<string, string, RosDialect, int, string> BadDefinitions() => new()
    {
        { "Bad.msg", "int32 x\nint33 y", RosDialect.Ros2, 2, "unknown primitive type 'int33'" },
        { "Bad.msg", "float x", RosDialect.Ros1, 1, "unknown primitive type 'float'" },
        { "Bad.msg", "time t", RosDialect.Ros2, 1, "ROS 2 writes builtin_interfaces/Time" },
        { "Bad.msg", "wstring w", RosDialect.Ros1, 1, "'wstring' is a ROS 2 primitive" },
        { "Bad.msg", "# c\nint32[<=x] a", RosDialect.Ros2, 2, "malformed array bound in 'int32[<=x]'" },
        { "Bad.msg", "int32[0] a", RosDialect.Ros2, 1, "malformed array bound in 'int32[0]'" },
        { "Bad.msg", "int32[5 a", RosDialect.Ros2, 1, "malformed array bound in 'int32[5'" },
        { "Bad.msg", "int32[<=5] a", RosDialect.Ros1, 1, "bounded arrays are ROS 2 only" },
        { "Bad.msg", "string<=0 s", RosDialect.Ros2, 1, "malformed string bound" },
        { "Bad.msg", "int32<=3 s", RosDialect.Ros2, 1, "only ROS 2 strings have a bound" },
        { "Bad.msg", "geometry_msgs/Point P=1", RosDialect.Ros2, 1, "constant P is of type geometry_msgs/Point" },
        { "Bad.msg", "int32[] A=1", RosDialect.Ros2, 1, "constant A is of type int32[]" },
        { "Bad.msg", "time T=1", RosDialect.Ros1, 1, "constant T is of type time" },
        { "Bad.msg", "uint8 X=256", RosDialect.Ros1, 1, "bad value '256' for constant X of type uint8" },
        { "Bad.msg", "int32 X=abc", RosDialect.Ros2, 1, "bad value 'abc' for constant X of type int32" },
        { "Bad.msg", "bool X=yes", RosDialect.Ros2, 1, "bad value 'yes' for constant X of type bool" },
        { "Bad.msg", "float32 X=1e39", RosDialect.Ros2, 1, "bad value '1e39' for constant X of type float32" },
        { "Bad.msg", "int32 X=", RosDialect.Ros2, 1, "constant X has no value" },
        { "Bad.msg", "string S=\"open", RosDialect.Ros2, 1, "has no closing" },
        { "Bad.msg", "int32 x\nint32 y\nfloat64 x", RosDialect.Ros1, 3, "'x' is defined twice" },
        { "Bad.msg", "int32 X=1\nint32 X", RosDialect.Ros2, 2, "'X' is defined twice" },
        { "Bad.msg", "int32 x 5", RosDialect.Ros1, 1, "ROS 1 has no default values" },
        { "Bad.msg", "int32 x five", RosDialect.Ros2, 1, "bad default value 'five' for field x of type int32" },
        { "Bad.msg", "int32[2] a [1, 2, 3]", RosDialect.Ros2, 1, "3 elements" },
        { "Bad.msg", "int32[<=1] a [1, 2]", RosDialect.Ros2, 1, "2 elements" },
        { "Bad.msg", "int32[] a 1", RosDialect.Ros2, 1, "an array default is written [a, b, ...]" },
        { "Bad.msg", "string<=2 s \"abc\"", RosDialect.Ros2, 1, "more than the bound 2" },
        { "Bad.msg", "geometry_msgs/Point p 1", RosDialect.Ros2, 1, "cannot have a default value" },
        { "Bad.msg", "int32", RosDialect.Ros2, 1, "has a type but no name" },
        { "Bad.msg", "int32 9x", RosDialect.Ros2, 1, "'9x' is not a field name" },
        { "Bad.msg", "a/b/C x", RosDialect.Ros2, 1, "malformed type 'a/b/C'" },
        { "Bad.msg", "int32 x\n---\nint32 y", RosDialect.Ros2, 2, "a .msg has no '---' separator" },
        { "Bad.srv", "int32 a\nint32 b", RosDialect.Ros1, 2, "a .srv needs a '---' line" },
        { "Bad.srv", "int32 a\n---\n---", RosDialect.Ros2, 3, "this is a second" },
        { "Bad.action", "int32 order\n---\nint32[] sequence", RosDialect.Ros2, 3, "an .action needs two '---' lines (goal, result, feedback); found 1" },
        { "Bad.action", "---\n---\n---", RosDialect.Ros1, 3, "this is a third" },
        { "Bad.txt", "int32 x", RosDialect.Ros2, 1, "none of .msg, .srv and .action" },
    };

    [Theory]
    [MemberData(nameof(BadDefinitions))]
    public void A_bad_definition_is_refused_naming_its_file_and_line(string file, string text, RosDialect dialect, int line, string problem)
    {
        var error = Assert.Throws<MessageDefinitionException>(() => InterfaceParser.Parse("rossharp_test_msgs", "msg/" + file, text, dialect));

        Assert.Equal("msg/" + file, error.File);
        Assert.Equal(line, error.Line);
        Assert.Contains(problem, error.Problem, StringComparison.Ordinal);
        Assert.StartsWith($"msg/{file}:{line}: ", error.Message, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("int32 x\nint32 Probe", 2, "the class's own name")]
    [InlineData("string RosMessageName=x", 1, "the constant that holds the ROS type name")]
    public void A_name_ROS_allows_but_CSharp_cannot_compile_is_refused_by_the_emitter_naming_file_and_line(string text, int line, string problem)
    {
        InterfaceDefinition definition = InterfaceParser.Parse("rossharp_test_msgs", "msg/Probe.msg", text, RosDialect.Ros1);

        var error = Assert.Throws<MessageDefinitionException>(() => CSharpEmitter.Emit(definition));

        Assert.Equal(("msg/Probe.msg", line), (error.File, error.Line));
        Assert.Contains(problem, error.Problem, StringComparison.Ordinal);
    }

    [Fact]
    public void A_package_name_that_is_no_ROS_name_is_an_argument_error()
    {
        Assert.Throws<ArgumentException>(() => InterfaceParser.Parse("my-package", "A.msg", "int32 x", RosDialect.Ros2));
    }
}

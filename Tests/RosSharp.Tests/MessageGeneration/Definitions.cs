namespace RosSharp.Tests.MessageGeneration;

using RosSharp.MessageGeneration;

/// <summary>Definitions the generator's tests share: each exercises several constructs at once.</summary>
internal static class Definitions
{
    /// <summary>The test package's name; its ROS# namespace is <c>…MessageTypes.RossharpTest</c>.</summary>
    public const string Package = "rossharp_test_msgs";

    /// <summary>ROS 2: constants, defaults, bounds, fixed arrays, nested types of this and other packages, a keyword field.</summary>
    public const string Ros2Tricky = """
        # A message that uses every construct of a ROS 2 definition.
        # Second line of the header comment.

        int32 MAX=5 # the bound
        string GREETING="a # b" # a '#' inside a string constant is not a comment
        float32 RATIO=0.5
        bool ENABLED=true
        uint64 BIG=18446744073709551615
        int64 SMALL=-9223372036854775808
        string ESCAPED="tab\there \"q\""

        # documented field
        int32 x 5
        string s "hi"
        int32[] a [1, 2]
        string[<=3] names ["x, y", 'z']
        int32[<=5] bounded
        float32[2] pair [0.5, -1]
        float64[9] matrix
        string<=10 short_text
        wstring wide
        byte raw
        char letter
        uint8[] data
        geometry_msgs/Point position
        Inner[2] inners
        builtin_interfaces/Time stamp
        int32 class
        """;

    /// <summary>ROS 2: a message of the same package, which <see cref="Ros2Tricky"/> nests.</summary>
    public const string Ros2Inner = """
        float64 value
        """;

    /// <summary>ROS 2: a stand-in for geometry_msgs/msg/Point, of a package of the test's own.</summary>
    public const string Ros2Point = """
        float64 x
        float64 y
        float64 z
        """;

    /// <summary>ROS 1: Header shorthand, time and duration, byte and char, a verbatim string constant, a fixed array.</summary>
    public const string Ros1Tricky = """
        # ROS 1 constructs.
        Header header
        time stamp
        duration timeout
        byte small
        char letter
        string FOO="a # b"
        int8 LOW=-128 # lowest
        float64[9] covariance
        geometry_msgs/Point position
        """;

    /// <summary>ROS 1: a service.</summary>
    public const string Ros1AddTwoInts = """
        int64 a
        int64 b
        ---
        int64 sum
        """;

    /// <summary>A service with an empty request, as std_srvs/Trigger.</summary>
    public const string Trigger = """
        ---
        bool success   # indicate successful run of triggered service
        string message # informational, e.g. for error messages
        """;

    /// <summary>The Fibonacci action of actionlib_tutorials (ROS 1).</summary>
    public const string Ros1Fibonacci = """
        #goal definition
        int32 order
        ---
        #result definition
        int32[] sequence
        ---
        #feedback
        int32[] sequence
        """;

    /// <summary>The Fibonacci action of action_tutorials_interfaces (ROS 2).</summary>
    public const string Ros2Fibonacci = """
        int32 order
        ---
        int32[] sequence
        ---
        int32[] partial_sequence
        """;

    /// <summary>Parses <paramref name="text"/> as <paramref name="file"/> of <see cref="Package"/>.</summary>
    public static InterfaceDefinition Parse(string file, string text, RosDialect dialect, string package = Package) =>
        InterfaceParser.Parse(package, file, text, dialect);
}

namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System;
using RosSharp.RosBridgeClient;
using Xunit;
using Ros1Fibonacci = RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using Ros2Fibonacci = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

[TestKind(Kind.Unit)]
public class MessageNameTests
{
    [Fact]
    public void Each_dialect_declares_its_own_type_name()
    {
        Assert.Equal("actionlib_tutorials/FibonacciActionGoal", Message.GetRosMessageName<Ros1Fibonacci.FibonacciActionGoal>());
        Assert.Equal("action_tutorials_interfaces/action/Fibonacci", Message.GetRosMessageName<Ros2Fibonacci.FibonacciAction>());
    }

    [Fact]
    public void A_type_without_a_name_is_refused_with_its_name_in_the_error()
    {
        var error = Assert.Throws<ArgumentException>(() => Message.GetRosMessageName<Nameless>());
        Assert.Contains(nameof(Nameless), error.Message, StringComparison.Ordinal);
    }

    private sealed class Nameless : Message
    {
    }
}

namespace RosSharp.Tests.MessageGeneration;

extern alias ros2;

using System.Collections.Generic;
using RosSharp.MessageGeneration;
using Xunit;

[TestKind(Kind.Unit)]
public class CSharpEmitterOptionsTests
{
    [Theory]
    [InlineData("std_msgs", "Std")]
    [InlineData("std_srvs", "Std")]
    [InlineData("geometry_msgs", "Geometry")]
    [InlineData("sensor_msgs", "Sensor")]
    [InlineData("actionlib_msgs", "Actionlib")]
    [InlineData("action_msgs", "Action")]
    [InlineData("rosapi", "Rosapi")]
    [InlineData("rosapi_msgs", "Rosapi")]
    [InlineData("unique_identifier_msgs", "UniqueIdentifier")]
    [InlineData("builtin_interfaces", "BuiltinInterfaces")]
    [InlineData("action_tutorials_interfaces", "ActionTutorialsInterfaces")]
    [InlineData("actionlib_tutorials", "ActionlibTutorials")]
    [InlineData("nav_msgs", "Nav")]
    [InlineData("my_robot_actions", "MyRobot")]
    public void A_package_goes_to_the_namespace_ROS_sharp_gives_it(string package, string space)
    {
        Assert.Equal("RosSharp.RosBridgeClient.MessageTypes." + space, CSharpEmitterOptions.Default.NamespaceOf(package));
    }

    [Fact]
    public void A_package_given_its_own_namespace_goes_there_and_the_others_under_the_root()
    {
        var options = new CSharpEmitterOptions
        {
            RootNamespace = "My.Messages",
            PackageNamespaces = new Dictionary<string, string> { ["std_msgs"] = "ros2::RosSharp.RosBridgeClient.MessageTypes.Std" },
        };

        Assert.Equal("ros2::RosSharp.RosBridgeClient.MessageTypes.Std", options.NamespaceOf("std_msgs"));
        Assert.Equal("My.Messages.Geometry", options.NamespaceOf("geometry_msgs"));
    }
}

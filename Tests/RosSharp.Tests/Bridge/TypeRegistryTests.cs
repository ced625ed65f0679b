namespace RosSharp.Tests.Bridge;

using System.Collections.Generic;
using System.IO;
using System.Linq;
using RosSharp.Bridge.Types;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>
/// The bridge's registry over every vendored definition: each type of each dialect resolves,
/// nested types included, and a message of defaults passes its own check unchanged.
/// </summary>
[TestKind(Kind.Unit)]
public class TypeRegistryTests
{
    [Theory]
    [InlineData("ros1")]
    [InlineData("ros2")]
    public void Every_vendored_type_of_a_dialect_resolves_and_its_defaults_pass_their_own_check(string dialect)
    {
        // Only this dialect's files: a ROS 1 type must not lean on ROS 2's definitions, or the reverse.
        var registry = new TypeRegistry(path => path.StartsWith(dialect + "/", System.StringComparison.Ordinal) ? TypeRegistry.ReadEmbedded(path) : null);
        string[] paths = TypeRegistry.EmbeddedPaths.Where(path => path.StartsWith(dialect + "/", System.StringComparison.Ordinal)).ToArray();
        var problems = new List<string>();
        bool ros2 = dialect == "ros2";

        foreach (string path in paths)
        {
            string[] parts = path.Split('/');
            string package = parts[1];
            string name = Path.GetFileNameWithoutExtension(parts[3]);
            string type = ros2 ? $"{package}/{parts[2]}/{name}" : $"{package}/{name}";
            var conformers = new List<(string Part, MessageConformer? Conformer)>();
            switch (parts[2])
            {
                case "msg":
                    conformers.Add((type, registry.Message(type)));
                    break;
                case "srv":
                    ServiceTypes? service = registry.Service(type);
                    conformers.Add((type + " request", service?.Request));
                    conformers.Add((type + " response", service?.Response));
                    break;
                case "action" when ros2:
                    ActionTypes? action = registry.Action(type);
                    conformers.Add((type + " goal", action?.Goal));
                    conformers.Add((type + " result", action?.Result));
                    conformers.Add((type + " feedback", action?.Feedback));
                    break;
                default:
                    // ROS 1: genaction's seven messages.
                    foreach (string suffix in new[] { "Action", "ActionGoal", "ActionResult", "ActionFeedback", "Goal", "Result", "Feedback" })
                    {
                        conformers.Add((type + suffix, registry.Message(type + suffix)));
                    }

                    break;
            }

            foreach ((string part, MessageConformer? conformer) in conformers)
            {
                if (conformer is null)
                {
                    problems.Add($"{part}: unknown");
                    continue;
                }

                RawJson defaults = conformer.Conform(new RawJson("{}"));
                if (conformer.Conform(defaults).Text != defaults.Text)
                {
                    problems.Add($"{part}: its defaults {defaults.Text} do not pass their own check unchanged");
                }
            }
        }

        Assert.True(paths.Length > 200, $"only {paths.Length} {dialect} definitions are embedded");
        Assert.Empty(problems);
    }

    [Theory]
    [InlineData("example_interfaces/srv/AddTwoInts_Request", "example_interfaces/srv/AddTwoInts")]
    [InlineData("example_interfaces/srv/AddTwoInts_Response", "example_interfaces/srv/AddTwoInts")]
    [InlineData("std_srvs/srv/Trigger_Request", "std_srvs/srv/Trigger")]
    public void A_message_lookup_of_a_service_parts_name_leaves_the_service_known(string partName, string service)
    {
        // Once a full-suite run looked such a name up first (a message class's ROS name), and every
        // bridge in the process then passed that service's calls on unchecked.
        var registry = new TypeRegistry(TypeRegistry.ReadEmbedded);

        _ = registry.Message(partName);
        ServiceTypes? known = registry.Service(service);

        Assert.NotNull(known);
        Assert.Throws<ConformanceException>(() => known!.Request.ConformArguments(new RawJson("""{"no_such_field":1}""")));
    }

    [Fact]
    public void Names_the_bridge_has_no_definition_for_are_unknown()
    {
        Assert.Null(TypeRegistry.Standard.Message("rossharp_unknown_msgs/Nothing"));
        Assert.Null(TypeRegistry.Standard.Message("std_msgs/NoSuchType"));
        Assert.Null(TypeRegistry.Standard.Message("String"));
        Assert.Null(TypeRegistry.Standard.Message("../std_msgs/msg/String"));
        Assert.Null(TypeRegistry.Standard.Service("std_msgs/String"));
        // ROS 2 actions are ROS 2's: a ROS 1 .action is no action type for send_action_goal.
        Assert.Null(TypeRegistry.Standard.Action("actionlib_tutorials/Fibonacci"));
        Assert.NotNull(TypeRegistry.Standard.Action("action_tutorials_interfaces/Fibonacci"));
    }
}

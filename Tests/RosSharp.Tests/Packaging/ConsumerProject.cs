namespace RosSharp.Tests.Packaging;

using System.IO;
using System.Linq;
using System.Xml.Linq;

/// <summary>
/// The files of a tiny console program as a RosSharp user writes it: a project referencing one
/// dialect's package by version (as a ROS# user references ROS#'s ROS1 or ROS2 package), ROS#'s own
/// Fibonacci files copied in unmodified, and a nuget.config that lets RosSharp.* come only from the
/// folder of freshly packed packages while every other package comes from the machine's own sources.
/// </summary>
internal static class ConsumerProject
{
    /// <summary>
    /// The program: ROS#'s own <c>FibonacciActionClient</c> sends a goal and is polled, as ROS#'s
    /// console example does, until its status is terminal; then, for ROS 2, a class from the source
    /// generator package is made and the async API sends a goal too.
    /// </summary>
    /// <remarks>Arguments: the bridge's address, the action's name, the order.</remarks>
    public const string Program = """
        using System;
        using System.Diagnostics;
        using System.Globalization;
        using System.Threading;
        using System.Threading.Tasks;
        using RosSharp.RosBridgeClient;
        using RosSharp.RosBridgeClient.Actionlib;
        using RosSharp.RosBridgeClient.Protocols;
        #if ROS2
        using RosSharp.RosBridgeClient.Actions.Ros2;
        using RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
        #endif

        int order = int.Parse(args[2], CultureInfo.InvariantCulture);
        var socket = new RosSocket(new WebSocketNetProtocol(args[0]));
        var upstream = new FibonacciActionClient(args[1], socket);
        upstream.Initialize();
        #if ROS2
        upstream.SetActionGoal(new FibonacciGoal { order = order });
        string succeeded = "STATUS_SUCCEEDED";
        #else
        upstream.fibonacciOrder = order;
        string succeeded = "SUCCEEDED";
        #endif
        upstream.SendGoal();
        var clock = Stopwatch.StartNew();
        while (upstream.GetStatusString() != succeeded && clock.Elapsed < TimeSpan.FromSeconds(30))
        {
            await Task.Delay(20);
        }

        Console.WriteLine("ROS# status: " + upstream.GetStatusString());
        Console.WriteLine("ROS# result: " + upstream.GetResultString());
        #if ROS2
        // A class the source generator package made from consumer_msgs/msg/Ping.msg, with a standard Header inside.
        var ping = new RosSharp.RosBridgeClient.MessageTypes.Consumer.Ping { header = new RosSharp.RosBridgeClient.MessageTypes.Std.Header { frame_id = "map" } };
        Console.WriteLine("Generated: " + Message.GetRosMessageName<RosSharp.RosBridgeClient.MessageTypes.Consumer.Ping>() + " frame " + ping.header.frame_id);
        using var limit = new CancellationTokenSource(TimeSpan.FromSeconds(30));
        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, args[1]);
        var goal = await client.SendGoalAsync(new FibonacciGoal { order = order }, limit.Token);
        await foreach (FibonacciFeedback feedback in goal.ReadFeedbackAsync(limit.Token))
        {
            Console.WriteLine("Feedback: " + string.Join(", ", feedback.partial_sequence));
        }

        GoalResult<FibonacciResult> result = await goal.GetResultAsync(TimeSpan.FromSeconds(30), limit.Token);
        Console.WriteLine("Status: " + result.Status);
        Console.WriteLine("Result: " + string.Join(", ", result.Result?.sequence ?? []));
        #endif
        await socket.CloseAsync();
        return upstream.GetStatusString() == succeeded ? 0 : 1;
        """;

    /// <summary>Writes the project into <paramref name="folder"/>.</summary>
    /// <param name="folder">An empty folder outside the repository.</param>
    /// <param name="package">The dialect's package: <c>RosSharp.Actions.Ros1</c> or <c>RosSharp.Actions.Ros2</c>.</param>
    /// <param name="version">Its version.</param>
    /// <param name="feed">The folder holding the packed .nupkg files.</param>
    /// <param name="packagesFolder">Where restore extracts packages: a folder of the test's own, so no earlier run's packages are used.</param>
    /// <param name="machinePackagesFolder">The machine's packages folder, read-only, so third-party packages need no download.</param>
    /// <param name="machineSources">The names of the machine's enabled package sources.</param>
    public static void Write(string folder, string package, string version, string feed, string packagesFolder, string machinePackagesFolder, string[] machineSources)
    {
        // Empty files stop MSBuild from looking further up for a Directory.Build.* of someone else.
        File.WriteAllText(Path.Combine(folder, "Directory.Build.props"), "<Project />\n");
        File.WriteAllText(Path.Combine(folder, "Directory.Build.targets"), "<Project />\n");
        File.WriteAllText(Path.Combine(folder, "Program.cs"), Program);
        foreach (string upstream in Directory.GetFiles(SourceTree.PathOf("Tests", "RosSharpUpstream"), "*.cs"))
        {
            File.Copy(upstream, Path.Combine(folder, Path.GetFileName(upstream)));
        }

        bool ros2 = package.EndsWith("Ros2", System.StringComparison.Ordinal);
        if (ros2)
        {
            Directory.CreateDirectory(Path.Combine(folder, "consumer_msgs", "msg"));
            File.WriteAllText(Path.Combine(folder, "consumer_msgs", "msg", "Ping.msg"), "std_msgs/Header header\nstring text \"hi\"\n");
        }

        new XDocument(
            new XElement("Project",
                new XAttribute("Sdk", "Microsoft.NET.Sdk"),
                new XElement("PropertyGroup",
                    new XElement("OutputType", "Exe"),
                    new XElement("TargetFramework", "net10.0"),
                    new XElement("ImplicitUsings", "disable"),
                    new XElement("TreatWarningsAsErrors", "true"),
                    // ROS#'s files predate nullable reference types, and each console example has a Main
                    // beside this program's top-level statements (CS7022: that Main is not the entry point).
                    new XElement("Nullable", "disable"),
                    new XElement("NoWarn", "$(NoWarn);CS7022"),
                    // As in the repository: the registry copy here may serve a newer patch of a dependency.
                    new XElement("WarningsNotAsErrors", "NU1603")),
                new XElement("ItemGroup",
                    new XElement("PackageReference", new XAttribute("Include", package), new XAttribute("Version", version)),
                    ros2 ? new XElement("PackageReference", new XAttribute("Include", "RosSharp.MessageGeneration.SourceGenerator"), new XAttribute("Version", version), new XAttribute("PrivateAssets", "all")) : null),
                ros2 ? new XElement("PropertyGroup", new XElement("RosDialect", "ros2")) : null,
                ros2 ? new XElement("ItemGroup", new XElement("AdditionalFiles", new XAttribute("Include", "consumer_msgs/**/*.msg"))) : null))
            .Save(Path.Combine(folder, "Consumer.csproj"));

        const string Feed = "rossharp-under-test";
        new XDocument(
            new XElement("configuration",
                new XElement("config",
                    new XElement("add", new XAttribute("key", "globalPackagesFolder"), new XAttribute("value", packagesFolder))),
                new XElement("fallbackPackageFolders",
                    new XElement("add", new XAttribute("key", "machine"), new XAttribute("value", machinePackagesFolder))),
                new XElement("packageSources",
                    new XElement("add", new XAttribute("key", Feed), new XAttribute("value", feed))),
                new XElement("packageSourceMapping",
                    new XElement("packageSource", new XAttribute("key", Feed),
                        new XElement("package", new XAttribute("pattern", "RosSharp.*"))),
                    machineSources.Select(source => new XElement("packageSource", new XAttribute("key", source),
                        new XElement("package", new XAttribute("pattern", "*")))))))
            .Save(Path.Combine(folder, "nuget.config"));
    }
}

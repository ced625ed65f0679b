namespace RosSharp.Tests.Packaging;

extern alias ros2;

using System.IO;
using System.Linq;
using System.Xml.Linq;

/// <summary>
/// The files of a tiny console program as a RosSharp user writes it: a project referencing
/// RosSharp.Actions by version, and a nuget.config that lets RosSharp.* come only from the folder
/// of freshly packed packages while every other package comes from the machine's own sources.
/// </summary>
internal static class ConsumerProject
{
    /// <summary>The program: connects, sends a Fibonacci goal with the async API, prints each feedback, the status and the result.</summary>
    /// <remarks>Arguments: the bridge's address, the action's name, the order.</remarks>
    public const string Program = """
        using System;
        using System.Globalization;
        using System.Threading;
        using RosSharp.RosBridgeClient;
        using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
        using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
        using RosSharp.RosBridgeClient.Protocols;

        using var limit = new CancellationTokenSource(TimeSpan.FromSeconds(30));
        await using var socket = new RosSocket(new WebSocketNetProtocol(args[0]), RosSocketOptions.Default with { AutoConnect = false });
        await socket.ConnectAsync(limit.Token);

        var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, args[1]);
        var goal = await client.SendGoalAsync(new FibonacciGoal { order = int.Parse(args[2], CultureInfo.InvariantCulture) }, limit.Token);
        await foreach (FibonacciFeedback feedback in goal.ReadFeedbackAsync(limit.Token))
        {
            Console.WriteLine("Feedback: " + string.Join(", ", feedback.partial_sequence));
        }

        GoalResult<FibonacciResult> result = await goal.GetResultAsync(TimeSpan.FromSeconds(30), limit.Token);
        Console.WriteLine("Status: " + result.Status);
        Console.WriteLine("Result: " + string.Join(", ", result.Result?.sequence ?? []));
        await socket.CloseAsync();
        return result.Succeeded ? 0 : 1;
        """;

    /// <summary>Writes the project into <paramref name="folder"/>.</summary>
    /// <param name="folder">An empty folder outside the repository.</param>
    /// <param name="version">The RosSharp.Actions version to reference.</param>
    /// <param name="feed">The folder holding the packed .nupkg files.</param>
    /// <param name="packagesFolder">Where restore extracts packages: a folder of the test's own, so no earlier run's packages are used.</param>
    /// <param name="machinePackagesFolder">The machine's packages folder, read-only, so third-party packages need no download.</param>
    /// <param name="machineSources">The names of the machine's enabled package sources.</param>
    public static void Write(string folder, string version, string feed, string packagesFolder, string machinePackagesFolder, string[] machineSources)
    {
        // Empty files stop MSBuild from looking further up for a Directory.Build.* of someone else.
        File.WriteAllText(Path.Combine(folder, "Directory.Build.props"), "<Project />\n");
        File.WriteAllText(Path.Combine(folder, "Directory.Build.targets"), "<Project />\n");
        File.WriteAllText(Path.Combine(folder, "Program.cs"), Program);
        new XDocument(
            new XElement("Project",
                new XAttribute("Sdk", "Microsoft.NET.Sdk"),
                new XElement("PropertyGroup",
                    new XElement("OutputType", "Exe"),
                    new XElement("TargetFramework", "net10.0"),
                    new XElement("Nullable", "enable"),
                    new XElement("ImplicitUsings", "disable"),
                    new XElement("TreatWarningsAsErrors", "true"),
                    // As in the repository: the registry copy here may serve a newer patch of a dependency.
                    new XElement("WarningsNotAsErrors", "NU1603")),
                new XElement("ItemGroup",
                    new XElement("PackageReference", new XAttribute("Include", "RosSharp.Actions"), new XAttribute("Version", version)))))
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

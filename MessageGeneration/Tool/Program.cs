namespace RosSharp.MessageGeneration.Tool;

using System;
using System.CommandLine;
using System.IO;
using System.Linq;

/// <summary>
/// <c>rossharp-msggen --ros 1|2 [--output DIR] [--package-name NAME] PATH...</c>: writes RosSharp
/// message classes from ROS definitions, as ROS#'s RosMsgGen does, but all or nothing.
/// </summary>
internal static class Program
{
    private const int ExitOk = 0;
    private const int ExitFailed = 1;
    private const int ExitUsage = 2;

    /// <summary>RosMsgGen's default output folder, under the current one.</summary>
    private const string DefaultOutput = "RosSharpMessages";

    private const string Description = """
        Writes RosSharp message classes (C#, one class per file) from ROS .msg, .srv and .action definitions.

        Each PATH is a package folder (its msg/*.msg, srv/*.srv and action/*.action), a folder searched
        at any depth for package folders (those with msg/, srv/, action/ or a package.xml), or a single
        definition file (of the package above its msg/, srv/ or action/ folder). A package's name is
        package.xml's <name>, else its folder's name.

        Files are written as DIR/<Package>/<msg|srv|action>/<Class>.cs, in the namespace
        RosSharp.RosBridgeClient.MessageTypes.<Package> (ROS#'s: geometry_msgs -> Geometry), with
        an action's wrappers (<Name>ActionGoal, ...) beside its goal, result and feedback. ROS 1's
        std_msgs/Time and Duration are left out: RosSharp.MessageTypes.Ros1 has them by hand.

        All or nothing: every definition is read and emitted before any file is written. On any
        problem each is printed to standard error as file:line: problem, nothing is written, and
        the exit code is 1. Exit code 2: bad usage.
        """;

    public static int Main(string[] args)
    {
        var ros = new Option<string>("--ros")
        {
            Description = "ROS generation of the definitions: 1 (genmsg) or 2 (rosidl)",
            Required = true,
        };
        ros.AcceptOnlyFromAmong("1", "2");
        var output = new Option<string>("--output", "-o")
        {
            Description = "folder to write into, made if missing",
            HelpName = "DIR",
            DefaultValueFactory = _ => DefaultOutput,
        };
        var packageName = new Option<string?>("--package-name", "-n")
        {
            Description = "the ROS package name of every definition, in place of package.xml's or the folder's",
            HelpName = "NAME",
        };
        var paths = new Argument<string[]>("PATH")
        {
            Description = "package folder, folder of packages, or .msg/.srv/.action file",
            Arity = ArgumentArity.OneOrMore,
        };

        // The paths take every token the options do not, so a mistyped option would be read as a path.
        paths.Validators.Add(result =>
        {
            foreach (var token in result.Tokens)
            {
                if (token.Value.StartsWith('-') && !File.Exists(token.Value) && !Directory.Exists(token.Value))
                {
                    result.AddError($"Unrecognized option '{token.Value}'.");
                }
            }
        });

        var root = new RootCommand(Description);
        root.Options.Add(ros);
        root.Options.Add(output);
        root.Options.Add(packageName);
        root.Arguments.Add(paths);
        root.SetAction(parsed => Run(
            parsed.GetValue(ros) == "1" ? RosDialect.Ros1 : RosDialect.Ros2,
            parsed.GetValue(output)!,
            parsed.GetValue(packageName),
            parsed.GetValue(paths)!));

        ParseResult result = root.Parse(args);
        if (result.Errors.Count > 0)
        {
            // One line per error, as the other programs print them.
            foreach (var error in result.Errors)
            {
                Console.Error.WriteLine("error: " + string.Join(" ", error.Message.Split('\n').Select(part => part.Trim())));
            }

            Console.Error.WriteLine($"Try '{root.Name} --help'.");
            return ExitUsage;
        }

        return result.Invoke();
    }

    private static int Run(RosDialect dialect, string output, string? packageName, string[] paths)
    {
        var inputs = new InputCollector(packageName);
        foreach (string path in paths)
        {
            inputs.Add(path);
        }

        var generation = new Generation(dialect);
        foreach (DefinitionSource source in inputs.Sources)
        {
            generation.Add(source);
        }

        var errors = inputs.Errors.Concat(generation.Errors).ToList();
        if (errors.Count > 0)
        {
            foreach (string error in errors)
            {
                Console.Error.WriteLine(error);
            }

            Console.Error.WriteLine($"rossharp-msggen: {Count(errors.Count, "problem")}; nothing written.");
            return ExitFailed;
        }

        try
        {
            OutputWriter.Write(output, generation.Files);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            Console.Error.WriteLine($"{output}: cannot write: {e.Message}");
            Console.Error.WriteLine("rossharp-msggen: nothing written.");
            return ExitFailed;
        }

        if (generation.Skipped.Count > 0)
        {
            Console.WriteLine($"Left out {string.Join(", ", generation.Skipped)}: RosSharp.MessageTypes.Ros1 has them by hand.");
        }

        Console.WriteLine($"Wrote {Count(generation.Files.Count, "file")} from {Count(generation.Definitions, "definition")} in {Count(inputs.PackageCount, "package")} to {output}.");
        return ExitOk;
    }

    private static string Count(int count, string noun) => $"{count} {noun}{(count == 1 ? "" : "s")}";
}

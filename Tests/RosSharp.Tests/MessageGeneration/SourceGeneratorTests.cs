extern alias SourceGenerator;

namespace RosSharp.Tests.MessageGeneration;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Collections.Immutable;
using System.Linq;
using System.Reflection;
using System.Threading.Tasks;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using RosSharp.MessageGeneration;
using RosSharp.RosBridgeClient;
using Xunit;
using RosMessageGenerator = SourceGenerator::RosSharp.MessageGeneration.SourceGenerator.RosMessageGenerator;

/// <summary>The source generator run by Roslyn's own driver, as a build runs it, on additional files with their metadata.</summary>
[TestKind(Kind.Unit)]
public class SourceGeneratorTests
{
    private const string Space = "RosSharp.RosBridgeClient.MessageTypes.";

    private const string Point = "float64 x\nfloat64 y 2.5\n";

    private const string AddTwoInts = "int64 a\nint64 b\n---\nint64 sum\n";

    private const string Countdown = "int32 from\n---\nbool done\n---\nint32 left\n";

    private static readonly Dictionary<string, string> Ros2Project = new() { ["RosDialect"] = "ros2" };

    [Fact(Timeout = 120_000)]
    public async Task Definitions_become_classes_that_compile_with_the_names_of_their_dialect_and_package()
    {
        (_, GeneratorDriverRunResult run, _) = await RunAsync(
            Ros2Project,
            ("/p/demo_msgs/msg/Point2.msg", Point, null),
            ("/p/demo_msgs/action/Countdown.action", Countdown, null),
            ("/p/legacy/AddTwoInts.srv", AddTwoInts, new() { ["RosDialect"] = "ros1", ["RosPackage"] = "legacy_srvs" }));

        Assert.Empty(run.Diagnostics);
        string[] hints = run.Results.Single().GeneratedSources.Select(source => source.HintName).OrderBy(name => name, StringComparer.Ordinal).ToArray();
        string[] expected =
        {
            Space + "Demo.CountdownAction.g.cs", Space + "Demo.CountdownActionFeedback.g.cs", Space + "Demo.CountdownActionGoal.g.cs",
            Space + "Demo.CountdownActionResult.g.cs", Space + "Demo.CountdownFeedback.g.cs", Space + "Demo.CountdownGoal.g.cs",
            Space + "Demo.CountdownResult.g.cs", Space + "Demo.Point2.g.cs",
            Space + "Legacy.AddTwoIntsRequest.g.cs", Space + "Legacy.AddTwoIntsResponse.g.cs",
        };
        Assert.Equal(expected, hints);

        Assembly assembly = await Task.Run(() => GeneratedAssembly.Compile("SourceGenerated", RosDialect.Ros2, run.GeneratedTrees));
        Type point = assembly.GetType(Space + "Demo.Point2", throwOnError: true)!;
        Assert.Equal("demo_msgs/msg/Point2", Message.GetRosMessageName(point));
        Assert.Equal(2.5, point.GetProperty("y")!.GetValue(Activator.CreateInstance(point)));
        Assert.Equal("demo_msgs/action/CountdownGoal", Message.GetRosMessageName(assembly.GetType(Space + "Demo.CountdownGoal", throwOnError: true)!));
        Assert.Equal("legacy_srvs/AddTwoInts", Message.GetRosMessageName(assembly.GetType(Space + "Legacy.AddTwoIntsRequest", throwOnError: true)!));
    }

    [Fact(Timeout = 120_000)]
    public async Task Standard_packages_keep_ROS_sharp_namespaces_and_RosPackageNamespaces_places_any_package()
    {
        (_, GeneratorDriverRunResult run, _) = await RunAsync(
            new() { ["RosDialect"] = "ros2", ["RosPackageNamespaces"] = "demo_msgs=My.Demo; old_msgs = My.Old" },
            ("/p/demo_msgs/msg/Stamped.msg", "std_msgs/Header header\nint32 v\n", null),
            ("/p/old_msgs/msg/Old.msg", "int32 v\n", new() { ["RosDialect"] = "ros1" }));

        Assert.Empty(run.Diagnostics);
        Assembly assembly = await Task.Run(() => GeneratedAssembly.Compile("SourceGeneratedNamespaces", RosDialect.Ros2, run.GeneratedTrees));
        Assert.Equal(typeof(ros2::RosSharp.RosBridgeClient.MessageTypes.Std.Header), assembly.GetType("My.Demo.Stamped", throwOnError: true)!.GetProperty("header")!.PropertyType);
        Assert.Equal("old_msgs/Old", Message.GetRosMessageName(assembly.GetType("My.Old.Old", throwOnError: true)!));
    }

    [Fact(Timeout = 120_000)]
    public async Task An_invalid_RosPackageNamespaces_entry_is_an_error_of_the_project()
    {
        (_, GeneratorDriverRunResult run, _) = await RunAsync(
            new() { ["RosDialect"] = "ros2", ["RosPackageNamespaces"] = "demo_msgs=My.Demo;geometry_msgs:My.Geometry" },
            ("/p/demo_msgs/msg/Point2.msg", Point, null));

        Diagnostic error = Assert.Single(run.Diagnostics);
        Assert.Equal("RSMG006", error.Id);
        Assert.Equal(DiagnosticSeverity.Error, error.Severity);
        Assert.Equal(Location.None, error.Location);
        Assert.Contains("'geometry_msgs:My.Geometry'", error.GetMessage(), StringComparison.Ordinal);
        Assert.Equal(new[] { "My.Demo.Point2.g.cs" }, run.Results.Single().GeneratedSources.Select(source => source.HintName));
    }

    [Fact(Timeout = 120_000)]
    public async Task A_malformed_definition_is_an_error_at_its_line_and_gives_no_class_while_the_others_still_do()
    {
        const string bad = "# a comment\nint32 a\nfloat65 b\nint32 c\n";
        (_, GeneratorDriverRunResult run, _) = await RunAsync(
            Ros2Project,
            ("/p/demo_msgs/msg/Bad.msg", bad, null),
            ("/p/demo_msgs/msg/Point2.msg", Point, null));

        Diagnostic error = Assert.Single(run.Diagnostics);
        Assert.Equal("RSMG001", error.Id);
        Assert.Equal(DiagnosticSeverity.Error, error.Severity);
        Assert.Contains("float65", error.GetMessage(), StringComparison.Ordinal);
        FileLinePositionSpan where = error.Location.GetLineSpan();
        Assert.Equal("/p/demo_msgs/msg/Bad.msg", where.Path);
        Assert.Equal(2, where.StartLinePosition.Line);
        Assert.Equal(0, where.StartLinePosition.Character);
        Assert.Equal(new Microsoft.CodeAnalysis.Text.LinePosition(2, "float65 b".Length), where.EndLinePosition);
        Assert.Equal(bad.IndexOf("float65", StringComparison.Ordinal), error.Location.SourceSpan.Start);
        Assert.Equal(new[] { Space + "Demo.Point2.g.cs" }, run.Results.Single().GeneratedSources.Select(source => source.HintName));
    }

    public static TheoryData<string, string, string?, string?, string> Unusable => new()
    {
        // path, project dialect, item dialect, item package, the diagnostic
        { "/p/demo_msgs/msg/Point2.msg", "", null, null, "RSMG002" },
        { "/p/demo_msgs/msg/Point2.msg", "ros2", "ros3", null, "RSMG003" },
        { "/p/Point2.msg", "ros2", null, null, "RSMG004" },
        { "/p/demo_msgs/msg/Point2.msg", "ros2", null, "Demo-Msgs", "RSMG004" },
    };

    [Theory(Timeout = 120_000)]
    [MemberData(nameof(Unusable))]
    public async Task A_definition_without_a_usable_dialect_or_package_is_an_error_at_its_file_and_gives_no_class(
        string path, string projectDialect, string? itemDialect, string? itemPackage, string id)
    {
        var metadata = new Dictionary<string, string>();
        if (itemDialect is not null)
        {
            metadata["RosDialect"] = itemDialect;
        }

        if (itemPackage is not null)
        {
            metadata["RosPackage"] = itemPackage;
        }

        (_, GeneratorDriverRunResult run, _) = await RunAsync(new() { ["RosDialect"] = projectDialect }, (path, Point, metadata));

        Diagnostic error = Assert.Single(run.Diagnostics);
        Assert.Equal(id, error.Id);
        Assert.Equal(DiagnosticSeverity.Error, error.Severity);
        Assert.Equal(path, error.Location.GetLineSpan().Path);
        Assert.Empty(run.Results.Single().GeneratedSources);
    }

    [Fact(Timeout = 120_000)]
    public async Task Two_definitions_of_one_class_are_an_error_and_the_first_one_wins()
    {
        (_, GeneratorDriverRunResult run, _) = await RunAsync(
            Ros2Project,
            ("/p/demo_msgs/msg/Point2.msg", Point, null),
            ("/q/demo_msgs/msg/Point2.msg", "int8 z\n", null));

        Diagnostic error = Assert.Single(run.Diagnostics);
        Assert.Equal("RSMG005", error.Id);
        Assert.Equal("/q/demo_msgs/msg/Point2.msg", error.Location.GetLineSpan().Path);
        GeneratedSourceResult source = Assert.Single(run.Results.Single().GeneratedSources);
        Assert.Contains("public double x", source.SourceText.ToString(), StringComparison.Ordinal);
    }

    [Fact(Timeout = 120_000)]
    public async Task Editing_one_definition_regenerates_that_one_and_takes_the_others_from_the_cache()
    {
        (GeneratorDriver driver, _, ImmutableArray<AdditionalText> texts) = await RunAsync(
            Ros2Project,
            ("/p/demo_msgs/msg/Point2.msg", Point, null),
            ("/p/demo_msgs/action/Countdown.action", Countdown, null));
        AdditionalText edited = new TestAdditionalText("/p/demo_msgs/msg/Point2.msg", Point + "float64 z\n");

        driver = await Task.Run(() => driver.ReplaceAdditionalText(texts[0], edited).RunGenerators(Compilation()));
        GeneratorRunResult run = driver.GetRunResult().Results.Single();

        Dictionary<string, IncrementalStepRunReason> generated = run.TrackedSteps[RosMessageGenerator.GenerateStep]
            .SelectMany(step => step.Outputs)
            .ToDictionary(output => Path(output.Value), output => output.Reason);
        Assert.Equal(IncrementalStepRunReason.Modified, generated["/p/demo_msgs/msg/Point2.msg"]);
        Assert.Equal(IncrementalStepRunReason.Cached, generated["/p/demo_msgs/action/Countdown.action"]);
        Assert.Contains("public double z", run.GeneratedSources.Single(source => source.HintName == Space + "Demo.Point2.g.cs").SourceText.ToString(), StringComparison.Ordinal);
        Assert.Equal(8, run.GeneratedSources.Length);

        // New options of the same values (as an IDE makes them): each file is read again, found equal, and nothing is generated again.
        driver = await Task.Run(() => driver.WithUpdatedAnalyzerConfigOptions(Options(Ros2Project)).RunGenerators(Compilation()));
        run = driver.GetRunResult().Results.Single();
        Assert.All(run.TrackedSteps[RosMessageGenerator.ReadStep].SelectMany(step => step.Outputs), output => Assert.Equal(IncrementalStepRunReason.Unchanged, output.Reason));
        Assert.All(run.TrackedSteps[RosMessageGenerator.GenerateStep].SelectMany(step => step.Outputs), output => Assert.Equal(IncrementalStepRunReason.Cached, output.Reason));
        Assert.Equal(8, run.GeneratedSources.Length);
    }

    private static string Path(object generationResult) =>
        (string)generationResult.GetType().GetProperty("Path")!.GetValue(generationResult)!;

    private static TestAnalyzerConfigOptionsProvider Options(Dictionary<string, string> properties, Dictionary<string, Dictionary<string, string>>? metadata = null) =>
        new(properties, metadata ?? new Dictionary<string, Dictionary<string, string>>());

    private static CSharpCompilation Compilation() => GeneratedAssembly.Compilation("Empty", RosDialect.Ros2, Array.Empty<SyntaxTree>());

    /// <summary>Runs the generator on the files off the test thread (Roslyn takes seconds at first), so the timeout holds.</summary>
    private static Task<(GeneratorDriver Driver, GeneratorDriverRunResult Run, ImmutableArray<AdditionalText> Texts)> RunAsync(
        Dictionary<string, string> properties,
        params (string Path, string Text, Dictionary<string, string>? Metadata)[] files) => Task.Run(() =>
    {
        ImmutableArray<AdditionalText> texts = files.Select(file => (AdditionalText)new TestAdditionalText(file.Path, file.Text)).ToImmutableArray();
        GeneratorDriver driver = CSharpGeneratorDriver.Create(
            new[] { new RosMessageGenerator().AsSourceGenerator() },
            texts,
            GeneratedAssembly.ParseOptions,
            Options(properties, files.Where(file => file.Metadata is not null).ToDictionary(file => file.Path, file => file.Metadata!)),
            new GeneratorDriverOptions(IncrementalGeneratorOutputKind.None, trackIncrementalGeneratorSteps: true));
        driver = driver.RunGenerators(Compilation());
        return (driver, driver.GetRunResult(), texts);
    });
}

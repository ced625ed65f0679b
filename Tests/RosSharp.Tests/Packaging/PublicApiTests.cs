namespace RosSharp.Tests.Packaging;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using PublicApiGenerator;
using RosSharp.RosBridgeClient;
using Xunit;
using Xunit.Abstractions;
using Ros1Header = RosSharp.RosBridgeClient.MessageTypes.Std.Header;
using Ros1Status = RosSharp.RosBridgeClient.Actionlib.ActionStatus;
using Ros2Header = ros2::RosSharp.RosBridgeClient.MessageTypes.Std.Header;
using Ros2Status = ros2::RosSharp.RosBridgeClient.Actionlib.ActionStatus;

/// <summary>
/// Each package's public API against the listing approved in <c>Packaging/Api/</c>, so that a
/// change to what consumers compile against is a reviewed diff and never an accident.
/// </summary>
[TestKind(Kind.Packaging)]
public class PublicApiTests
{
    /// <summary>Set to <c>1</c> to rewrite the approved listings from the current build.</summary>
    public const string ApproveVariable = "ROSSHARP_APPROVE_API";

    /// <summary>The command that rewrites every listing, as docs/getting-started.md gives it.</summary>
    public const string ApproveCommand = "dotnet test Tests/RosSharp.Tests --filter FullyQualifiedName~RosSharp.Tests.Packaging.PublicApiTests -e " + ApproveVariable + "=1";

    private static readonly Dictionary<string, Assembly> Packages = new[]
    {
        typeof(Message).Assembly,
        typeof(RosSocket).Assembly,
        typeof(RosSharp.RosBridgeClient.Serializers.ISerializer).Assembly,
        typeof(Ros1Header).Assembly,
        typeof(Ros2Header).Assembly,
        typeof(RosSharp.RosBridgeClient.Actions.Core.GoalIds).Assembly,
        typeof(Ros1Status).Assembly,
        typeof(Ros2Status).Assembly,
        typeof(RosSharp.MessageGeneration.InterfaceParser).Assembly,
    }.ToDictionary(assembly => assembly.GetName().Name!);

    private readonly ITestOutputHelper output;

    public PublicApiTests(ITestOutputHelper output)
    {
        this.output = output;
    }

    public static TheoryData<string> PackageAssemblies() => new(Packages.Keys.OrderBy(name => name, StringComparer.Ordinal));

    [Theory]
    [MemberData(nameof(PackageAssemblies))]
    public void The_public_API_is_the_approved_one(string assemblyName)
    {
        string current = Listing(Packages[assemblyName]);
        string file = ApprovedFile(assemblyName);
        string? approved = File.Exists(file) ? Normalize(File.ReadAllText(file)) : null;
        if (approved == current)
        {
            return;
        }

        if (Environment.GetEnvironmentVariable(ApproveVariable) == "1")
        {
            File.WriteAllText(file, current);
            output.WriteLine($"Rewrote {file}; review the diff and commit it.");
            return;
        }

        string relative = Path.GetRelativePath(SourceTree.Root, file).Replace('\\', '/');
        Assert.Fail(approved is null
            ? $"{relative} is missing. Create it with:\n  {ApproveCommand}\nthen commit it."
            : $"The public API of {assemblyName} is not the approved one in {relative}.\n{Difference(approved, current)}\n"
              + $"A removed or changed member breaks consumers' builds. If the change is intended, rewrite the listing with\n  {ApproveCommand}\n"
              + "and commit it with the change (raise the version in Directory.Build.props for a breaking one).");
    }

    [Fact]
    public void Every_approved_listing_belongs_to_a_package()
    {
        string[] stale = Directory.GetFiles(SourceTree.PathOf("Tests", "RosSharp.Tests", "Packaging", "Api"), "*.approved.txt")
            .Where(path => !Packages.ContainsKey(Path.GetFileName(path)[..^".approved.txt".Length]))
            .ToArray();
        if (Environment.GetEnvironmentVariable(ApproveVariable) == "1")
        {
            Array.ForEach(stale, File.Delete);
            return;
        }

        Assert.True(stale.Length == 0, $"Listings of no package: {string.Join(", ", stale.Select(Path.GetFileName))}. Delete them, or run\n  {ApproveCommand}");
    }

    private static string ApprovedFile(string assemblyName) =>
        SourceTree.PathOf("Tests", "RosSharp.Tests", "Packaging", "Api", assemblyName + ".approved.txt");

    private static string Listing(Assembly assembly) =>
        Normalize(assembly.GeneratePublicApi(new ApiGeneratorOptions
        {
            // Assembly attributes carry the build's version and commit, which change without the API changing.
            IncludeAssemblyAttributes = false,
        }));

    private static string Normalize(string text) => text.Replace("\r\n", "\n").TrimEnd('\n') + "\n";

    /// <summary>The changed lines, each under the type it belongs to: enough to see what changed without a diff tool.</summary>
    private static string Difference(string approved, string current)
    {
        string[] before = approved.Split('\n');
        string[] after = current.Split('\n');

        // Longest common subsequence, from the end, so the walk below goes forwards.
        var common = new int[before.Length + 1, after.Length + 1];
        for (int i = before.Length - 1; i >= 0; i--)
        {
            for (int j = after.Length - 1; j >= 0; j--)
            {
                common[i, j] = before[i] == after[j] ? common[i + 1, j + 1] + 1 : Math.Max(common[i + 1, j], common[i, j + 1]);
            }
        }

        var lines = new List<string> { "(- approved, + now)" };
        string? space = null;
        string? type = null;
        string? shownType = null;
        void Add(string sign, string line)
        {
            if (type != shownType)
            {
                lines.Add($"  in {space}: {type}");
                shownType = type;
            }

            lines.Add($"  {sign} {line.Trim()}");
        }

        void Track(string line)
        {
            if (line.StartsWith("namespace ", StringComparison.Ordinal))
            {
                space = line["namespace ".Length..].Trim();
            }

            type = TypeDeclaredBy(line) ?? type;
        }

        for (int i = 0, j = 0; i < before.Length || j < after.Length;)
        {
            if (i < before.Length && j < after.Length && before[i] == after[j])
            {
                Track(before[i]);
                i++;
                j++;
            }
            else if (j < after.Length && (i == before.Length || common[i, j + 1] >= common[i + 1, j]))
            {
                Track(after[j]);
                Add("+", after[j++]);
            }
            else
            {
                Track(before[i]);
                Add("-", before[i++]);
            }
        }

        const int Shown = 40;
        return lines.Count > Shown ? string.Join("\n", lines.Take(Shown)) + $"\n  … and {lines.Count - Shown} more lines." : string.Join("\n", lines);
    }

    /// <summary>The type a listing line declares (one indentation step in), or <c>null</c> for a member or anything else.</summary>
    private static string? TypeDeclaredBy(string line) =>
        line.StartsWith("    ", StringComparison.Ordinal) && !line.StartsWith("     ", StringComparison.Ordinal)
        && (line.Contains(" class ", StringComparison.Ordinal) || line.Contains(" struct ", StringComparison.Ordinal)
            || line.Contains(" interface ", StringComparison.Ordinal) || line.Contains(" enum ", StringComparison.Ordinal)
            || line.Contains(" record ", StringComparison.Ordinal) || line.Contains(" delegate ", StringComparison.Ordinal))
            ? line.Trim()
            : null;
}

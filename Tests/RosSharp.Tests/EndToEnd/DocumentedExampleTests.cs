namespace RosSharp.Tests.EndToEnd;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using RosSharp.Tests.Packaging;
using Xunit;

/// <summary>
/// The pages still show the code and commands the tests run: <see cref="ReadmeExampleTests"/> runs a
/// copy of each documented example between markers that name its page, and these tests read that
/// page and find every line of the copy in its C# blocks, so an edit of either side alone fails.
/// </summary>
[TestKind(Kind.Unit)]
public class DocumentedExampleTests
{
    [Fact]
    public void The_readme_shows_the_ros2_example_that_runs()
    {
        AssertPageShows("README.md", ("printed.Add(", "Console.WriteLine("));
    }

    [Fact]
    public void The_porting_page_shows_the_ros_sharp_face_example_that_runs()
    {
        AssertPageShows(
            "docs/porting-from-ros-sharp.md",
            ("new RosSharp.Samples.Fibonacci.Ros2.FibonacciActionClient(", "new FibonacciActionClient("),
            ("new WebSocketNetProtocol(session.Bridge.Uri)", "new WebSocketNetProtocol(\"ws://localhost:9090\")"),
            ("await fibonacciActionClient.Outcome.WaitAsync(TimeSpan.FromSeconds(30));", "await fibonacciActionClient.Outcome;"),
            ("bool success = fibonacciActionClient.lastResultSuccess;", "Console.WriteLine(fibonacciActionClient.lastResultSuccess);"));
    }

    [Fact]
    public void The_getting_started_page_gives_the_command_that_rewrites_the_api_listings()
    {
        string page = File.ReadAllText(SourceTree.PathOf("docs", "getting-started.md"));
        Assert.Contains(PublicApiTests.ApproveCommand, page, StringComparison.Ordinal);
    }

    /// <summary>
    /// Every line of the test's copy marked as coming from <paramref name="page"/> is a line of one of
    /// the page's C# blocks, comments aside, once each stated difference is applied to the copy.
    /// </summary>
    private static void AssertPageShows(string page, params (string Tested, string Documented)[] differences)
    {
        string[] source = File.ReadAllLines(SourceTree.PathOf("Tests", "RosSharp.Tests", "EndToEnd", "ReadmeExampleTests.cs"));
        int start = Array.FindIndex(source, line => line.Contains($"// --- from {page},", StringComparison.Ordinal));
        Assert.True(start >= 0, $"ReadmeExampleTests has no copy marked as coming from {page}.");
        int end = Array.FindIndex(source, start, line => line.Contains("// --- end of the documented code ---", StringComparison.Ordinal));
        Assert.True(end > start, $"The copy from {page} has no end marker.");

        var documented = new HashSet<string>(CSharpBlockLines(File.ReadAllText(SourceTree.PathOf(page.Split('/')))), StringComparer.Ordinal);
        var tested = source[(start + 1)..end]
            .Select(line => differences.Aggregate(line, (text, difference) => text.Replace(difference.Tested, difference.Documented, StringComparison.Ordinal)))
            .Select(WithoutComment)
            .Where(line => line.Length > 0)
            .ToList();

        Assert.NotEmpty(tested);
        string[] missing = tested.Where(line => !documented.Contains(line)).ToArray();
        Assert.True(missing.Length == 0, $"{page} no longer shows these lines of the code the tests run:\n{string.Join("\n", missing)}");
    }

    /// <summary>The trimmed lines, comments removed, of every <c>```csharp</c> block of a Markdown page.</summary>
    private static IEnumerable<string> CSharpBlockLines(string markdown)
    {
        bool inside = false;
        foreach (string line in markdown.Split('\n'))
        {
            string trimmed = line.Trim();
            if (trimmed.StartsWith("```", StringComparison.Ordinal))
            {
                inside = !inside && trimmed == "```csharp";
                continue;
            }

            if (inside && WithoutComment(line) is { Length: > 0 } code)
            {
                yield return code;
            }
        }
    }

    // A comment starts at "//" after whitespace, so the "//" of a "ws://" address stays code.
    private static string WithoutComment(string line) => Regex.Replace(line, @"(^|\s)//.*$", string.Empty).Trim();
}

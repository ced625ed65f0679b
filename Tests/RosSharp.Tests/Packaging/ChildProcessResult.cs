namespace RosSharp.Tests.Packaging;

using System;
using System.Linq;

/// <summary>How a child process ended and what it printed.</summary>
internal sealed record ChildProcessResult(int ExitCode, string Output, string Error, TimeSpan Duration)
{
    /// <summary>The last lines of both outputs, for a failure message that shows why without drowning it.</summary>
    public string Tail(int lines = 40) =>
        $"--- standard output (last {lines} lines) ---\n{Last(Output, lines)}\n--- standard error (last {lines} lines) ---\n{Last(Error, lines)}";

    private static string Last(string text, int count) =>
        string.Join("\n", text.TrimEnd('\n').Split('\n').TakeLast(count));
}

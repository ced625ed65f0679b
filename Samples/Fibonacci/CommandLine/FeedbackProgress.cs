namespace RosSharp.Samples.Fibonacci.CommandLine;

using System;
using System.IO;

/// <summary>
/// Where the Fibonacci client's lines go. At an interactive terminal, the feedback lines
/// (<c>Feedback received: 0, 1, 1</c>) become one progress bar of the sequence growing toward its
/// order, redrawn in place; every other line, and every line when output is redirected, is
/// written as it is, so scripts and tests parse the reference's lines.
/// </summary>
/// <example>
/// <code>
/// var progress = FeedbackProgress.ForConsole(order, verbose);
/// var client = new FibonacciActionClient(actionName, socket, progress.WriteLine);
/// …
/// progress.Complete();   // before writing anything else, to standard error too
/// </code>
/// </example>
public sealed class FeedbackProgress
{
    /// <summary>How the reference's client starts a feedback line.</summary>
    public const string FeedbackPrefix = "Feedback received: ";

    private const int BarWidth = 30;
    private readonly object gate = new();
    private readonly TextWriter output;
    private readonly int terms;
    private int drawnLength;

    /// <summary>Lines for a goal of <paramref name="order"/>, written to <paramref name="output"/>.</summary>
    /// <param name="output">Where the lines go.</param>
    /// <param name="order">The goal's order; its sequence has <c>order + 1</c> terms.</param>
    /// <param name="interactive">Whether to draw feedback as a progress bar instead of writing its lines.</param>
    public FeedbackProgress(TextWriter output, int order, bool interactive)
    {
        this.output = output ?? throw new ArgumentNullException(nameof(output));
        terms = Math.Max(order + 1, 1);
        Interactive = interactive;
    }

    /// <summary>Whether feedback is drawn as a progress bar.</summary>
    public bool Interactive { get; }

    /// <summary>
    /// Standard output, with a progress bar when it is a terminal and logs are off: log lines on
    /// standard error would land in the middle of the bar.
    /// </summary>
    public static FeedbackProgress ForConsole(int order, bool verbose) =>
        new(Console.Out, order, interactive: !Console.IsOutputRedirected && !verbose);

    /// <summary>Writes <paramref name="line"/>, or redraws the bar when it is a feedback line and the output is interactive.</summary>
    public void WriteLine(string line)
    {
        lock (gate)
        {
            if (Interactive && TryReadFeedback(line, out int count, out string latest))
            {
                Draw(count, latest);
                return;
            }

            EndBar();
            output.WriteLine(line);
        }
    }

    /// <summary>Ends the bar's line, if one is drawn, so what is written next starts on a line of its own.</summary>
    public void Complete()
    {
        lock (gate)
        {
            EndBar();
        }
    }

    /// <summary>The bar for <paramref name="count"/> terms of <paramref name="total"/>, the last being <paramref name="latest"/>.</summary>
    public static string Bar(int count, int total, string latest)
    {
        total = Math.Max(total, Math.Max(count, 1));
        int filled = (int)Math.Round((double)BarWidth * Math.Max(count, 0) / total, MidpointRounding.AwayFromZero);
        return $"Feedback [{new string('#', filled)}{new string('-', BarWidth - filled)}] {count}/{total} terms, latest {latest}";
    }

    private static bool TryReadFeedback(string line, out int count, out string latest)
    {
        count = 0;
        latest = "";
        if (line is null || !line.StartsWith(FeedbackPrefix, StringComparison.Ordinal))
        {
            return false;
        }

        // ROS 2's client joins the terms with ", " and ROS 1's with ",": split on the comma alone.
        string[] parts = line.Substring(FeedbackPrefix.Length).Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
        count = parts.Length;
        latest = count > 0 ? parts[^1] : "";
        return true;
    }

    private void Draw(int count, string latest)
    {
        string bar = Bar(count, terms, latest);

        // \r returns to the line's start; spaces cover what a longer earlier bar left.
        output.Write("\r" + bar.PadRight(drawnLength));
        output.Flush();
        drawnLength = bar.Length;
    }

    private void EndBar()
    {
        if (drawnLength > 0)
        {
            output.WriteLine();
            drawnLength = 0;
        }
    }
}

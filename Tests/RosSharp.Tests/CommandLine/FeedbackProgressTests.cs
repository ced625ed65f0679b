namespace RosSharp.Tests.CommandLine;

using System.IO;
using RosSharp.Samples.Fibonacci.CommandLine;
using Xunit;

[TestKind(Kind.Unit)]
public class FeedbackProgressTests
{
    private static readonly string[] ClientLines =
    {
        "Feedback received: 0, 1",
        "Feedback received: 0, 1, 1",
        "Feedback received: 0, 1, 1, 2",
        "Result received: 0, 1, 1, 2",
        "Status: STATUS_SUCCEEDED",
    };

    [Fact]
    public void Redirected_output_gets_the_reference_lines_verbatim()
    {
        string output = WriteClientLines(interactive: false);

        Assert.Equal(string.Join("\n", ClientLines) + "\n", output);
    }

    [Fact]
    public void At_a_terminal_feedback_redraws_one_bar_in_place_and_the_next_line_starts_below_it()
    {
        string output = WriteClientLines(interactive: true);

        Assert.Equal(
            "\r" + FeedbackProgress.Bar(2, 4, "1")
            + "\r" + FeedbackProgress.Bar(3, 4, "1")
            + "\r" + FeedbackProgress.Bar(4, 4, "2")
            + "\nResult received: 0, 1, 1, 2\nStatus: STATUS_SUCCEEDED\n",
            output);
        Assert.DoesNotContain("Feedback received", output);
    }

    [Fact]
    public void The_bar_grows_toward_order_plus_one_terms()
    {
        Assert.Equal("Feedback [" + new string('#', 15) + new string('-', 15) + "] 2/4 terms, latest 1", FeedbackProgress.Bar(2, 4, "1"));
        Assert.Equal("Feedback [" + new string('#', 30) + "] 11/11 terms, latest 55", FeedbackProgress.Bar(11, 11, "55"));
        Assert.Equal("Feedback [" + new string('-', 30) + "] 0/11 terms, latest ", FeedbackProgress.Bar(0, 11, ""));
    }

    [Fact]
    public void A_shorter_bar_covers_what_a_longer_one_left()
    {
        var output = new StringWriter { NewLine = "\n" };
        var progress = new FeedbackProgress(output, order: 46, interactive: true);

        progress.WriteLine("Feedback received: 0, 1, 1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144, 233");
        progress.WriteLine("Feedback received: 0, 1");

        string longer = FeedbackProgress.Bar(14, 47, "233");
        string shorter = FeedbackProgress.Bar(2, 47, "1");
        Assert.Equal("\r" + longer + "\r" + shorter.PadRight(longer.Length), output.ToString());
    }

    [Fact]
    public void ROS_1_feedback_joined_without_spaces_is_read_as_well()
    {
        var output = new StringWriter { NewLine = "\n" };
        var progress = new FeedbackProgress(output, order: 4, interactive: true);

        progress.WriteLine("Feedback received: 0,1,1,2,3");

        Assert.Equal("\r" + FeedbackProgress.Bar(5, 5, "3"), output.ToString());
    }

    [Fact]
    public void Complete_ends_a_drawn_bar_with_one_line_break_and_otherwise_writes_nothing()
    {
        var output = new StringWriter { NewLine = "\n" };
        var progress = new FeedbackProgress(output, order: 1, interactive: true);

        progress.Complete();
        Assert.Equal("", output.ToString());

        progress.WriteLine("Feedback received: 0, 1");
        progress.Complete();
        progress.Complete();
        Assert.Equal("\r" + FeedbackProgress.Bar(2, 2, "1") + "\n", output.ToString());
    }

    /// <summary>What a client of order 3 writes, through a progress at a terminal or not, completed at the end.</summary>
    private static string WriteClientLines(bool interactive)
    {
        var output = new StringWriter { NewLine = "\n" };
        var progress = new FeedbackProgress(output, order: 3, interactive);
        foreach (string line in ClientLines)
        {
            progress.WriteLine(line);
        }

        progress.Complete();
        return output.ToString();
    }
}

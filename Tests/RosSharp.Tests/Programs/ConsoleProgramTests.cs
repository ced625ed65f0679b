namespace RosSharp.Tests.Programs;

using System;
using System.Linq;
using System.Net;
using System.Net.Sockets;
using System.Threading.Tasks;
using RosSharp.Tests.EndToEnd;
using Xunit;

// The three programs as a user runs them: separate processes, the console bridge between them.
public class ConsoleProgramTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(60);

    [Theory]
    [InlineData("1")]
    [InlineData("2")]
    public async Task Server_and_client_programs_complete_a_goal_through_the_console_bridge(string ros)
    {
        await using ProgramProcess bridge = ProgramProcess.Start("Bridge", "RosSharp.Bridge", "--port", "0");
        string uri = await BridgeUriAsync(bridge);
        string action = BridgeSession.UniqueName("fibonacci");
        await using ProgramProcess server = ProgramProcess.Start("Samples/FibonacciServer", "FibonacciServer", "--ros", ros, "--uri", uri, "--action", action, "--step", "0");
        await server.WaitForLineAsync(line => line.Contains("Waiting for goals", StringComparison.Ordinal), Limit);

        await using ProgramProcess client = ProgramProcess.Start("Samples/FibonacciClient", "FibonacciClient", "--ros", ros, "--uri", uri, "--action", action, "--order", "5");
        int exit = await client.ExitCodeAsync(Limit);

        Assert.True(exit == 0, client.AllText);
        string separator = ros == "2" ? ", " : ",";
        Assert.Contains($"Feedback received: 0{separator}1{separator}1", client.Output);
        Assert.Contains($"Result received: {string.Join(separator, 0, 1, 1, 2, 3, 5)}", client.Output);
        Assert.Contains(client.Output, line => line.StartsWith("Status: ", StringComparison.Ordinal) && line.Contains("SUCCEEDED", StringComparison.Ordinal));

        server.Terminate();
        Assert.Equal(0, await server.ExitCodeAsync(Limit));
        Assert.Contains("Fibonacci action server stopped.", server.Output);
    }

    [Theory]
    [InlineData("1", "PREEMPTED|RECALLED")]
    [InlineData("2", "STATUS_CANCELED")]
    public async Task The_client_program_cancels_on_request_and_exits_zero(string ros, string canceledStatuses)
    {
        await using ProgramProcess bridge = ProgramProcess.Start("Bridge", "RosSharp.Bridge", "--port", "0");
        string uri = await BridgeUriAsync(bridge);
        string action = BridgeSession.UniqueName("fibonacci");
        await using ProgramProcess server = ProgramProcess.Start("Samples/FibonacciServer", "FibonacciServer", "--ros", ros, "--uri", uri, "--action", action, "--step", "200ms");
        await server.WaitForLineAsync(line => line.Contains("Waiting for goals", StringComparison.Ordinal), Limit);

        await using ProgramProcess client = ProgramProcess.Start("Samples/FibonacciClient", "FibonacciClient", "--ros", ros, "--uri", uri, "--action", action, "--order", "30", "--cancel-after", "700ms");
        int exit = await client.ExitCodeAsync(Limit);

        Assert.True(exit == 0, client.AllText);
        // ROS 1 ends a goal canceled before it started RECALLED, one canceled while running PREEMPTED;
        // on a loaded machine the cancel may land in either window.
        Assert.Contains(client.Output, line => canceledStatuses.Split('|').Any(status => line == $"Status: {status}"));
    }

    [Theory]
    [InlineData("1")]
    [InlineData("2")]
    public async Task A_refused_order_makes_the_client_exit_one(string ros)
    {
        await using ProgramProcess bridge = ProgramProcess.Start("Bridge", "RosSharp.Bridge", "--port", "0");
        string uri = await BridgeUriAsync(bridge);
        string action = BridgeSession.UniqueName("fibonacci");
        await using ProgramProcess server = ProgramProcess.Start("Samples/FibonacciServer", "FibonacciServer", "--ros", ros, "--uri", uri, "--action", action, "--step", "0");
        await server.WaitForLineAsync(line => line.Contains("Waiting for goals", StringComparison.Ordinal), Limit);

        await using ProgramProcess client = ProgramProcess.Start("Samples/FibonacciClient", "FibonacciClient", "--ros", ros, "--uri", uri, "--action", action, "--order", "0");

        Assert.Equal(1, await client.ExitCodeAsync(Limit));
        Assert.Contains("The goal ended", client.AllText, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("1")]
    [InlineData("2")]
    public async Task With_no_action_server_the_client_says_so_in_one_line_and_exits_two(string ros)
    {
        await using ProgramProcess bridge = ProgramProcess.Start("Bridge", "RosSharp.Bridge", "--port", "0");
        string uri = await BridgeUriAsync(bridge);
        string action = BridgeSession.UniqueName("fibonacci");

        await using ProgramProcess client = ProgramProcess.Start("Samples/FibonacciClient", "FibonacciClient", "--ros", ros, "--uri", uri, "--action", action, "--order", "5", "--server-timeout", "500ms");

        Assert.True(await client.ExitCodeAsync(Limit) == 2, client.AllText);
        Assert.Equal($"no action server {action} answered within 0.5 s", Assert.Single(client.Errors));
        Assert.DoesNotContain(client.Output, line => line.StartsWith("Frame ID", StringComparison.Ordinal));
    }

    [Theory]
    [InlineData("1")]
    [InlineData("2")]
    public async Task A_goal_that_gets_no_result_ends_at_the_timeout_saying_the_server_may_be_gone(string ros)
    {
        await using ProgramProcess bridge = ProgramProcess.Start("Bridge", "RosSharp.Bridge", "--port", "0");
        string uri = await BridgeUriAsync(bridge);
        string action = BridgeSession.UniqueName("fibonacci");
        // A server too slow to finish before the client's timeout stands for one that went away.
        await using ProgramProcess server = ProgramProcess.Start("Samples/FibonacciServer", "FibonacciServer", "--ros", ros, "--uri", uri, "--action", action, "--step", "60s");
        await server.WaitForLineAsync(line => line.Contains("Waiting for goals", StringComparison.Ordinal), Limit);

        await using ProgramProcess client = ProgramProcess.Start("Samples/FibonacciClient", "FibonacciClient", "--ros", ros, "--uri", uri, "--action", action, "--order", "5", "--timeout", "1s");

        Assert.True(await client.ExitCodeAsync(Limit) == 2, client.AllText);
        Assert.Equal($"error: the goal did not end within 1 s; the action server {action} may be gone.", Assert.Single(client.Errors));
    }

    [Fact]
    public async Task Without_rosapi_the_ROS_2_client_says_it_cannot_check_and_sends_the_goal_anyway()
    {
        await using ProgramProcess bridge = ProgramProcess.Start("Bridge", "RosSharp.Bridge", "--port", "0", "--no-rosapi");
        string uri = await BridgeUriAsync(bridge);
        string action = BridgeSession.UniqueName("fibonacci");
        await using ProgramProcess server = ProgramProcess.Start("Samples/FibonacciServer", "FibonacciServer", "--ros", "2", "--uri", uri, "--action", action, "--step", "0");
        await server.WaitForLineAsync(line => line.Contains("Waiting for goals", StringComparison.Ordinal), Limit);

        await using ProgramProcess client = ProgramProcess.Start("Samples/FibonacciClient", "FibonacciClient", "--ros", "2", "--uri", uri, "--action", action, "--order", "5");

        Assert.True(await client.ExitCodeAsync(Limit) == 0, client.AllText);
        string warning = Assert.Single(client.Errors);
        Assert.StartsWith($"warning: cannot know whether action {action} has a server: rosapi is not answering", warning, StringComparison.Ordinal);
        Assert.EndsWith("; sending the goal anyway", warning, StringComparison.Ordinal);
        Assert.Contains(client.Output, line => line.StartsWith("Status: ", StringComparison.Ordinal) && line.Contains("SUCCEEDED", StringComparison.Ordinal));
    }

    [Theory]
    [InlineData("Samples/FibonacciClient", "FibonacciClient", "--order", "5")]
    [InlineData("Samples/FibonacciServer", "FibonacciServer")]
    public async Task An_unreachable_bridge_is_one_clear_line_and_exit_code_two(string project, string program, params string[] extra)
    {
        int port = FreePort();
        await using ProgramProcess process = ProgramProcess.Start(project, program, new[] { "--uri", $"ws://127.0.0.1:{port}" }.Concat(extra).ToArray());

        Assert.Equal(2, await process.ExitCodeAsync(Limit));
        string error = Assert.Single(process.Errors);
        Assert.Contains($"ws://127.0.0.1:{port}", error, StringComparison.Ordinal);
        Assert.Contains("connection refused", error, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("--ros", "3", "--order", "5")]
    [InlineData("--order", "five")]
    [InlineData("--order", "5", "--timeout", "soon")]
    [InlineData("--order", "5", "--server-timeout", "soon")]
    [InlineData("--order", "5", "--serializer", "xml")]
    public async Task Invalid_options_are_refused_with_exit_code_two(params string[] args)
    {
        await using ProgramProcess client = ProgramProcess.Start("Samples/FibonacciClient", "FibonacciClient", args);

        Assert.Equal(2, await client.ExitCodeAsync(Limit));
        Assert.StartsWith("error: ", client.Errors.First(), StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("Samples/FibonacciClient", "FibonacciClient", "--order")]
    [InlineData("Samples/FibonacciClient", "FibonacciClient", "--server-timeout")]
    [InlineData("Samples/FibonacciServer", "FibonacciServer", "--step")]
    [InlineData("Samples/FibonacciDemo", "FibonacciDemo", "--order")]
    [InlineData("Bridge", "RosSharp.Bridge", "--port")]
    [InlineData("Bridge", "RosSharp.Bridge", "--no-rosapi")]
    public async Task Help_describes_the_options(string project, string program, string option)
    {
        await using ProgramProcess process = ProgramProcess.Start(project, program, "--help");

        Assert.Equal(0, await process.ExitCodeAsync(Limit));
        Assert.Contains(process.Output, line => line.TrimStart().StartsWith(option, StringComparison.Ordinal));
    }

    [Theory]
    [InlineData("1")]
    [InlineData("2")]
    public async Task The_demo_runs_the_round_trip_and_exits_zero(string ros)
    {
        await using ProgramProcess demo = ProgramProcess.Start("Samples/FibonacciDemo", "FibonacciDemo", "--ros", ros, "--order", "5", "--step", "0");

        Assert.True(await demo.ExitCodeAsync(Limit) == 0, demo.AllText);
        Assert.Contains(demo.Output, line => line.StartsWith("[client] Feedback received: ", StringComparison.Ordinal));
        Assert.Contains(demo.Output, line => line.StartsWith("[client] Result received: 0", StringComparison.Ordinal) && line.EndsWith('5'));
        Assert.Contains("Demo finished: the goal succeeded.", demo.Output);
    }

    private static async Task<string> BridgeUriAsync(ProgramProcess bridge)
    {
        string line = await bridge.WaitForLineAsync(l => l.Contains("Listening on ws://", StringComparison.Ordinal), Limit);
        return line[line.IndexOf("ws://", StringComparison.Ordinal)..].Trim();
    }

    private static int FreePort()
    {
        using var listener = new TcpListener(IPAddress.Loopback, 0);
        listener.Start();
        return ((IPEndPoint)listener.LocalEndpoint).Port;
    }
}

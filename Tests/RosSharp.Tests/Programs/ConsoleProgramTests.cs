namespace RosSharp.Tests.Programs;

using System;
using System.Linq;
using System.Net;
using System.Net.Sockets;
using System.Threading.Tasks;
using RosSharp.Tests.EndToEnd;
using Xunit;

// The three programs as a user runs them: separate processes, the console bridge between them.
[TestKind(Kind.Programs)]
public class ConsoleProgramTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(60);

    [Theory]
    [InlineData("1")]
    [InlineData("2")]
    public async Task Server_and_client_programs_complete_a_goal_through_the_console_bridge(string ros)
    {
        await using ConsoleRun run = await ConsoleRun.StartAsync(ros, "0");

        await using ProgramProcess client = run.StartClient(ros, "--order", "5");
        int exit = await client.ExitCodeAsync(Limit);

        Assert.True(exit == 0, client.AllText);
        string separator = ros == "2" ? ", " : ",";
        Assert.Contains($"Feedback received: 0{separator}1{separator}1", client.Output);
        Assert.Contains($"Result received: {string.Join(separator, 0, 1, 1, 2, 3, 5)}", client.Output);
        Assert.Contains(client.Output, line => line.StartsWith("Status: ", StringComparison.Ordinal) && line.Contains("SUCCEEDED", StringComparison.Ordinal));

        run.Server!.Terminate();
        Assert.Equal(0, await run.Server.ExitCodeAsync(Limit));
        Assert.Contains("Fibonacci action server stopped.", run.Server.Output);
    }

    [Theory]
    [InlineData("1", "PREEMPTED|RECALLED")]
    [InlineData("2", "STATUS_CANCELED")]
    public async Task The_client_program_cancels_on_request_and_exits_zero(string ros, string canceledStatuses)
    {
        await using ConsoleRun run = await ConsoleRun.StartAsync(ros, "200ms");

        await using ProgramProcess client = run.StartClient(ros, "--order", "30", "--cancel-after", "700ms");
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
        await using ConsoleRun run = await ConsoleRun.StartAsync(ros, "0");

        await using ProgramProcess client = run.StartClient(ros, "--order", "0");

        Assert.Equal(1, await client.ExitCodeAsync(Limit));
        Assert.Contains("The goal ended", client.AllText, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData("1")]
    [InlineData("2")]
    public async Task With_no_action_server_the_client_says_so_in_one_line_and_exits_two(string ros)
    {
        await using ConsoleRun run = await ConsoleRun.StartAsync(serverRos: null);

        // Long enough for a freshly started client to hear rosapi's first answer on a loaded machine:
        // at 0.5 s the first call could time out, which reads as "rosapi is not answering".
        await using ProgramProcess client = run.StartClient(ros, "--order", "5", "--server-timeout", "3s");

        Assert.True(await client.ExitCodeAsync(Limit) == 2, client.AllText);
        Assert.Equal($"no action server {run.Action} answered within 3 s", Assert.Single(client.Errors));
        Assert.DoesNotContain(client.Output, line => line.StartsWith("Frame ID", StringComparison.Ordinal));
    }

    [Theory]
    [InlineData("1")]
    [InlineData("2")]
    public async Task A_goal_that_gets_no_result_ends_at_the_timeout_saying_the_server_may_be_gone(string ros)
    {
        // A server too slow to finish before the client's timeout stands for one that went away.
        await using ConsoleRun run = await ConsoleRun.StartAsync(ros, "60s");

        await using ProgramProcess client = run.StartClient(ros, "--order", "5", "--timeout", "1s");

        Assert.True(await client.ExitCodeAsync(Limit) == 2, client.AllText);
        Assert.Equal($"error: the goal did not end within 1 s; the action server {run.Action} may be gone.", Assert.Single(client.Errors));
    }

    [Fact]
    public async Task Without_rosapi_the_ROS_2_client_says_it_cannot_check_and_sends_the_goal_anyway()
    {
        await using ConsoleRun run = await ConsoleRun.StartAsync("2", "0", "--no-rosapi");

        await using ProgramProcess client = run.StartClient("2", "--order", "5");

        Assert.True(await client.ExitCodeAsync(Limit) == 0, client.AllText);
        string warning = Assert.Single(client.Errors);
        Assert.StartsWith($"warning: cannot know whether action {run.Action} has a server: rosapi is not answering", warning, StringComparison.Ordinal);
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

    /// <summary>The console bridge on a free port and, unless <c>serverRos</c> is null, a FibonacciServer waiting for goals on a fresh action name.</summary>
    private sealed class ConsoleRun : IAsyncDisposable
    {
        private readonly ProgramProcess bridge;

        private ConsoleRun(ProgramProcess bridge, string uri)
        {
            this.bridge = bridge;
            Uri = uri;
        }

        public string Uri { get; }

        public string Action { get; } = BridgeSession.UniqueName("fibonacci");

        public ProgramProcess? Server { get; private set; }

        public static async Task<ConsoleRun> StartAsync(string? serverRos, string step = "0", params string[] bridgeFlags)
        {
            ProgramProcess bridge = ProgramProcess.Start("Bridge", "RosSharp.Bridge", new[] { "--port", "0" }.Concat(bridgeFlags).ToArray());
            ConsoleRun? run = null;
            try
            {
                run = new ConsoleRun(bridge, await BridgeUriAsync(bridge));
                if (serverRos is not null)
                {
                    run.Server = ProgramProcess.Start("Samples/FibonacciServer", "FibonacciServer", "--ros", serverRos, "--uri", run.Uri, "--action", run.Action, "--step", step);
                    await run.Server.WaitForLineAsync(line => line.Contains("Waiting for goals", StringComparison.Ordinal), Limit);
                }

                return run;
            }
            catch
            {
                // Nothing the test cannot dispose is left running.
                await (run?.DisposeAsync() ?? bridge.DisposeAsync());
                throw;
            }
        }

        /// <summary>FibonacciClient of <paramref name="ros"/> on this bridge and action, with <paramref name="arguments"/> after.</summary>
        public ProgramProcess StartClient(string ros, params string[] arguments) =>
            ProgramProcess.Start("Samples/FibonacciClient", "FibonacciClient", new[] { "--ros", ros, "--uri", Uri, "--action", Action }.Concat(arguments).ToArray());

        public async ValueTask DisposeAsync()
        {
            if (Server is not null)
            {
                await Server.DisposeAsync();
            }

            await bridge.DisposeAsync();
        }
    }
}

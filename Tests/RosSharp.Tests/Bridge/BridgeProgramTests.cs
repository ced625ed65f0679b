namespace RosSharp.Tests.Bridge;

using System;
using System.IO;
using System.Linq;
using System.Runtime.InteropServices;
using System.Text.RegularExpressions;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using Xunit;

/// <summary>The console program, run as users run it: <c>dotnet RosSharp.Bridge.dll …</c>.</summary>
[TestKind(Kind.Programs)]
public class BridgeProgramTests
{
    [Fact]
    public async Task Help_prints_the_options_and_exits_0()
    {
        (int exit, string output, _) = await RunToEndAsync("--help");

        Assert.Equal(0, exit);
        Assert.Contains("--host", output);
        Assert.Contains("--port", output);
        Assert.Contains("--fragment-size", output);
        Assert.Contains("--send-queue-bytes", output);
    }

    [Theory]
    [InlineData("--bogus")]
    [InlineData("--port")]
    [InlineData("--port", "http")]
    [InlineData("--port", "70000")]
    public async Task A_bad_option_prints_one_line_and_exits_2(params string[] args)
    {
        (int exit, string output, string error) = await RunToEndAsync(args);

        Assert.Equal(2, exit);
        Assert.Equal("", output);
        Assert.Single(error.Split('\n', StringSplitOptions.RemoveEmptyEntries));
    }

    [Fact]
    public async Task With_port_0_it_prints_the_actual_address_serves_clients_and_stops_cleanly_on_a_signal()
    {
        await using ChildProcess bridge = Start("--port", "0");
        Uri uri = await ReadAddressAsync(bridge);
        Assert.Equal("127.0.0.1", uri.Host);
        Assert.NotEqual(0, uri.Port);
        await using (RosSocket client = await BridgeClient.ConnectAsync(uri))
        {
            await client.CaughtUpAsync();
        }

        if (!OperatingSystem.IsWindows())
        {
            // SIGTERM takes the same path as Ctrl+C; SIGINT may be ignored in a background job.
            Assert.Equal(0, Signals.Terminate(bridge.Id));
            Assert.Equal(0, await bridge.WaitForExitAsync(Wait.Default));
        }
    }

    [Fact]
    public async Task The_send_queue_wait_is_read_in_seconds_zero_turns_it_off_and_a_negative_one_is_refused_by_the_bridge()
    {
        (int exit, string help, _) = await RunToEndAsync("--help");
        BridgeCommandLine? longer = BridgeCommandLine.Parse(new[] { "--send-queue-wait", "2.5" }, out string? error);
        BridgeCommandLine? off = BridgeCommandLine.Parse(new[] { "--send-queue-wait=0" }, out _);

        Assert.Equal(0, exit);
        Assert.Contains("--send-queue-wait S", help);
        Assert.Null(error);
        Assert.Equal(TimeSpan.FromSeconds(2.5), longer!.Options.SendQueueWait);
        Assert.Equal(TimeSpan.Zero, off!.Options.SendQueueWait);
        Assert.Equal(TimeSpan.FromSeconds(1), RosBridgeServerOptions.Default.SendQueueWait);
        Assert.Contains("SendQueueWait = 00:00:02.5000000", longer.Options.ToString());
        Assert.Null(BridgeCommandLine.Parse(new[] { "--send-queue-wait", "soon" }, out string? notSeconds));
        Assert.Equal("--send-queue-wait takes 0 or a number of seconds from 0.001 to 2147483, not 'soon'", notSeconds);
        ArgumentException refused = await Assert.ThrowsAsync<ArgumentException>(() => RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, SendQueueWait = TimeSpan.FromSeconds(-1) }));
        Assert.Contains("SendQueueWait is -00:00:01; it must be zero (never wait) or positive", refused.Message);
    }

    private static string[] CommandLine(string[] args) =>
        new[] { Path.Combine(AppContext.BaseDirectory, "RosSharp.Bridge.dll") }.Concat(args).ToArray();

    private static string DotnetHost => Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet";

    private static ChildProcess Start(params string[] args) => ChildProcess.Start(DotnetHost, CommandLine(args));

    private static Task<(int Exit, string Output, string Error)> RunToEndAsync(params string[] args) =>
        ChildProcess.RunToEndAsync(DotnetHost, CommandLine(args), Wait.Default);

    private static async Task<Uri> ReadAddressAsync(ChildProcess bridge)
    {
        using var cts = new CancellationTokenSource(Wait.Default);
        while (await bridge.ReadLineAsync(cts.Token) is { } line)
        {
            Match match = Regex.Match(line, @"^Listening on (ws://\S+)$");
            if (match.Success)
            {
                return new Uri(match.Groups[1].Value);
            }
        }

        throw new InvalidOperationException("The bridge ended without printing its address: " + bridge.Error);
    }

    private static class Signals
    {
        private const int SigTerm = 15;

        public static int Terminate(int pid) => kill(pid, SigTerm);

        [DllImport("libc", SetLastError = true)]
        private static extern int kill(int pid, int sig);
    }
}

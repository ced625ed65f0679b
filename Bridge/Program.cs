namespace RosSharp.Bridge;

using System;
using System.IO;
using System.Net.Sockets;
using System.Runtime.InteropServices;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;

/// <summary>The console program: <c>dotnet run --project Bridge -- [--host 127.0.0.1] [--port 9090] [--auth-secret S] [--cert FILE]</c>.</summary>
internal static class Program
{
    private const int ExitOk = 0;
    private const int ExitFailed = 1;
    private const int ExitUsage = 2;

    public static async Task<int> Main(string[] args)
    {
        BridgeCommandLine? command = BridgeCommandLine.Parse(args, out string? error, Environment.GetEnvironmentVariable);
        if (command is null)
        {
            await Console.Error.WriteLineAsync($"RosSharp.Bridge: {error}; see --help.").ConfigureAwait(false);
            return ExitUsage;
        }

        if (command.ShowHelp)
        {
            await Console.Out.WriteLineAsync(BridgeCommandLine.Usage).ConfigureAwait(false);
            return ExitOk;
        }

        using ILoggerFactory loggers = LoggerFactory.Create(logging => logging
            .AddSimpleConsole(console =>
            {
                console.SingleLine = true;
                console.TimestampFormat = "HH:mm:ss ";
            })
            .SetMinimumLevel(LogLevel.Information)
            // Kestrel's per-request lines say nothing the bridge's own lines do not.
            .AddFilter("Microsoft", LogLevel.Warning));
        ILogger logger = loggers.CreateLogger("RosSharp.Bridge");

        using var stop = new CancellationTokenSource();
        // Ctrl+C and SIGTERM stop the bridge cleanly: connections are closed, not cut.
        using PosixSignalRegistration interrupt = PosixSignalRegistration.Create(PosixSignal.SIGINT, Stop);
        using PosixSignalRegistration terminate = PosixSignalRegistration.Create(PosixSignal.SIGTERM, Stop);

        RosBridgeServer bridge;
        try
        {
            bridge = await RosBridgeServer.StartAsync(command.Options with { LoggerFactory = loggers }, stop.Token).ConfigureAwait(false);
        }
        catch (Exception e) when (e is IOException or SocketException or ArgumentException or System.Security.Cryptography.CryptographicException)
        {
            logger.LogError("Cannot start the bridge on {Host}:{Port}: {Reason}", command.Options.Host, command.Options.Port, e.Message);
            return ExitFailed;
        }
        catch (OperationCanceledException)
        {
            return ExitOk;
        }

        await using (bridge.ConfigureAwait(false))
        {
            // Tests and scripts read the actual address from this line when --port is 0.
            await Console.Out.WriteLineAsync($"Listening on {bridge.Uri.GetLeftPart(UriPartial.Authority)}").ConfigureAwait(false);
            await Console.Out.FlushAsync().ConfigureAwait(false);
            try
            {
                await Task.Delay(Timeout.Infinite, stop.Token).ConfigureAwait(false);
            }
            catch (OperationCanceledException)
            {
                logger.LogInformation("Stopping.");
            }
        }

        return ExitOk;

        void Stop(PosixSignalContext context)
        {
            context.Cancel = true;
            stop.Cancel();
        }
    }
}

namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Bridge;

/// <summary>roslibjs 2.1.0 publisher and subscriber (Benchmarks/roslibjs/pubsub.mjs) through our bridge.</summary>
public static class RoslibjsThroughput
{
    private static readonly string Folder = Path.Combine(RepositoryPaths.Benchmarks, "roslibjs");

    /// <summary>Why roslibjs cannot run here, or null when it can (installing its packages with <c>npm ci</c> if needed).</summary>
    public static async Task<string?> PrepareAsync()
    {
        if (await RunAsync("node", Folder, TimeSpan.FromSeconds(20), "--version") is not { ExitCode: 0 })
        {
            return "not run: node missing";
        }

        if (Directory.Exists(Path.Combine(Folder, "node_modules", "roslib")))
        {
            return null;
        }

        Console.Error.WriteLine("roslibjs: npm ci in " + Folder);
        (int ExitCode, string Output)? ci = await RunAsync("npm", Folder, TimeSpan.FromMinutes(2), "ci", "--no-audit", "--no-fund");
        return ci is { ExitCode: 0 } ? null : "not run: npm ci failed: " + (ci?.Output.Trim() ?? "npm missing");
    }

    /// <summary>Messages per second for <paramref name="kind"/> (<c>string</c> or <c>image</c>) of <paramref name="bytes"/>.</summary>
    public static async Task<double> PerSecondAsync(string kind, int bytes, int warmup, int count, int window)
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        string[] args =
        {
            "pubsub.mjs", bridge.Uri.ToString(), kind, bytes.ToString(CultureInfo.InvariantCulture),
            warmup.ToString(CultureInfo.InvariantCulture), count.ToString(CultureInfo.InvariantCulture), window.ToString(CultureInfo.InvariantCulture),
        };
        (int ExitCode, string Output)? run = await RunAsync("node", Folder, Workload.Timeout, args);
        if (run is not { ExitCode: 0 })
        {
            throw new InvalidOperationException("roslibjs run failed: " + run?.Output);
        }

        string line = run.Value.Output.Trim().Split('\n')[^1];
        using JsonDocument result = JsonDocument.Parse(line);
        return result.RootElement.GetProperty("perSecond").GetDouble();
    }

    private static async Task<(int ExitCode, string Output)?> RunAsync(string program, string directory, TimeSpan timeout, params string[] args)
    {
        var start = new ProcessStartInfo(program)
        {
            WorkingDirectory = directory,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        foreach (string arg in args)
        {
            start.ArgumentList.Add(arg);
        }

        Process process;
        try
        {
            process = Process.Start(start)!;
        }
        catch (System.ComponentModel.Win32Exception)
        {
            return null;
        }

        using (process)
        {
            Task<string> output = process.StandardOutput.ReadToEndAsync();
            Task<string> errors = process.StandardError.ReadToEndAsync();
            try
            {
                await process.WaitForExitAsync().WaitAsync(timeout);
            }
            catch (TimeoutException)
            {
                process.Kill(entireProcessTree: true);
                return (-1, $"{program} timed out after {timeout.TotalSeconds} s");
            }

            return (process.ExitCode, await output + await errors);
        }
    }
}

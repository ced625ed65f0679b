namespace RosSharp.Tests.Packaging;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Text;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// Runs a program to its end with a time limit: standard input closed, both outputs captured, and
/// the whole process tree killed when the limit passes or the test gives up.
/// </summary>
internal static class ChildProcess
{
    /// <summary>The <c>dotnet</c> running these tests (the test host sets <c>DOTNET_HOST_PATH</c>), else the one on the path.</summary>
    public static string Dotnet => Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet";

    /// <summary>
    /// Runs <c>dotnet</c> with <paramref name="arguments"/> in <paramref name="folder"/>, in an
    /// environment of its own: none of the MSBuild variables the test host inherited from
    /// <c>dotnet test</c> (they would point the child's build at the parent's), English messages,
    /// no build nodes left running afterwards. A <c>null</c> in <paramref name="environment"/> removes that variable.
    /// </summary>
    public static Task<ChildProcessResult> RunDotnetAsync(string folder, TimeSpan timeout, IReadOnlyDictionary<string, string?>? environment, params string[] arguments)
    {
        var start = new ProcessStartInfo(Dotnet) { WorkingDirectory = folder };
        foreach (string name in start.Environment.Keys.Where(name => name.StartsWith("MSBUILD", StringComparison.OrdinalIgnoreCase)).ToArray())
        {
            start.Environment.Remove(name);
        }

        start.Environment["MSBUILDDISABLENODEREUSE"] = "1";
        start.Environment["DOTNET_CLI_UI_LANGUAGE"] = "en";
        start.Environment["DOTNET_NOLOGO"] = "1";
        start.Environment["DOTNET_CLI_TELEMETRY_OPTOUT"] = "1";
        foreach ((string name, string? value) in environment ?? new Dictionary<string, string?>())
        {
            if (value is null)
            {
                start.Environment.Remove(name);
            }
            else
            {
                start.Environment[name] = value;
            }
        }

        foreach (string argument in arguments)
        {
            start.ArgumentList.Add(argument);
        }

        return RunAsync(start, timeout);
    }

    /// <summary>Runs <paramref name="start"/> to its end; a <see cref="TimeoutException"/> with what it printed when <paramref name="timeout"/> passes first.</summary>
    public static async Task<ChildProcessResult> RunAsync(ProcessStartInfo start, TimeSpan timeout)
    {
        start.UseShellExecute = false;
        start.RedirectStandardInput = true;
        start.RedirectStandardOutput = true;
        start.RedirectStandardError = true;
        var output = new StringBuilder();
        var error = new StringBuilder();
        using var process = new Process { StartInfo = start };
        process.OutputDataReceived += (_, line) => Append(output, line.Data);
        process.ErrorDataReceived += (_, line) => Append(error, line.Data);
        var clock = Stopwatch.StartNew();
        if (!process.Start())
        {
            throw new InvalidOperationException($"'{Describe(start)}' did not start.");
        }

        try
        {
            process.StandardInput.Close();
            process.BeginOutputReadLine();
            process.BeginErrorReadLine();
            using var limit = new CancellationTokenSource(timeout);
            try
            {
                // Also waits for the end of both redirected outputs, so nothing printed is lost.
                await process.WaitForExitAsync(limit.Token);
            }
            catch (OperationCanceledException)
            {
                throw new TimeoutException(
                    $"'{Describe(start)}' did not end within {timeout.TotalSeconds:0} s; it was killed.\n"
                    + new ChildProcessResult(-1, Snapshot(output), Snapshot(error), clock.Elapsed).Tail());
            }

            return new ChildProcessResult(process.ExitCode, Snapshot(output), Snapshot(error), clock.Elapsed);
        }
        finally
        {
            if (!process.HasExited)
            {
                process.Kill(entireProcessTree: true);
                process.WaitForExit(5_000);
            }
        }
    }

    /// <summary>The command line as a person would type it, for messages.</summary>
    public static string Describe(ProcessStartInfo start) =>
        string.Join(" ", new[] { start.FileName }.Concat(start.ArgumentList).Select(part => part.Contains(' ', StringComparison.Ordinal) ? $"\"{part}\"" : part));

    private static void Append(StringBuilder text, string? line)
    {
        if (line is not null)
        {
            lock (text)
            {
                text.Append(line).Append('\n');
            }
        }
    }

    private static string Snapshot(StringBuilder text)
    {
        lock (text)
        {
            return text.ToString();
        }
    }
}

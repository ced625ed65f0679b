namespace RosSharp.Tests;

using System;
using System.Collections.Generic;
using System.ComponentModel;
using System.Diagnostics;
using System.Text;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;

/// <summary>
/// A program a test runs as a child process: its standard output line by line as it comes, its
/// standard error kept for the failure message, every wait bounded, and the process (with its
/// children) killed when disposed if it is still running.
/// </summary>
internal sealed class ChildProcess : IAsyncDisposable, IDisposable
{
    private static readonly TimeSpan ExitGrace = TimeSpan.FromSeconds(5);

    private readonly Process process;
    private readonly Channel<string> lines = Channel.CreateUnbounded<string>(new UnboundedChannelOptions { SingleReader = true });
    private readonly StringBuilder error = new();
    private readonly TaskCompletionSource<bool> errorClosed = new(TaskCreationOptions.RunContinuationsAsynchronously);

    private ChildProcess(Process process, string description)
    {
        this.process = process;
        Description = description;
    }

    /// <summary>The command line, for messages.</summary>
    public string Description { get; }

    /// <summary>The process id.</summary>
    public int Id => process.Id;

    public bool HasExited => process.HasExited;

    /// <summary>What the process has written to standard error so far.</summary>
    public string Error
    {
        get
        {
            lock (error)
            {
                return error.ToString();
            }
        }
    }

    /// <summary>Starts <paramref name="fileName"/> with <paramref name="arguments"/>, its standard streams redirected as UTF-8.</summary>
    /// <exception cref="Win32Exception">The program cannot be started (for example, it does not exist).</exception>
    public static ChildProcess Start(string fileName, IEnumerable<string> arguments, string? workingDirectory = null, IReadOnlyDictionary<string, string>? environment = null)
    {
        var start = new ProcessStartInfo(fileName)
        {
            RedirectStandardInput = true,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            StandardOutputEncoding = Encoding.UTF8,
            StandardErrorEncoding = Encoding.UTF8,
            UseShellExecute = false,
            WorkingDirectory = workingDirectory ?? "",
        };
        foreach (KeyValuePair<string, string> variable in environment ?? new Dictionary<string, string>())
        {
            start.Environment[variable.Key] = variable.Value;
        }

        foreach (string argument in arguments)
        {
            start.ArgumentList.Add(argument);
        }

        var process = new Process { StartInfo = start };
        var child = new ChildProcess(process, fileName + " " + string.Join(" ", start.ArgumentList));
        process.OutputDataReceived += (_, e) =>
        {
            if (e.Data is null)
            {
                child.lines.Writer.TryComplete();
            }
            else
            {
                child.lines.Writer.TryWrite(e.Data);
            }
        };
        process.ErrorDataReceived += (_, e) =>
        {
            if (e.Data is null)
            {
                child.errorClosed.TrySetResult(true);
                return;
            }

            lock (child.error)
            {
                child.error.AppendLine(e.Data);
            }
        };
        if (!process.Start())
        {
            throw new InvalidOperationException($"{child.Description} did not start.");
        }

        // Nothing is ever typed at it: a program that reads standard input sees its end at once.
        process.StandardInput.Close();
        process.BeginOutputReadLine();
        process.BeginErrorReadLine();
        return child;
    }

    /// <summary>Runs a program to its end and returns its exit code and everything it printed.</summary>
    public static async Task<(int Exit, string Output, string Error)> RunToEndAsync(string fileName, IEnumerable<string> arguments, TimeSpan timeout)
    {
        await using ChildProcess child = Start(fileName, arguments);
        var output = new StringBuilder();
        using var cts = new CancellationTokenSource(timeout);
        try
        {
            while (await child.ReadLineAsync(cts.Token) is { } line)
            {
                output.AppendLine(line);
            }
        }
        catch (OperationCanceledException)
        {
            throw new TimeoutException($"{child.Description} did not end within {timeout.TotalSeconds:0.#} s.");
        }

        int exit = await child.WaitForExitAsync(timeout);
        return (exit, output.ToString(), child.Error);
    }

    /// <summary>The next line of standard output, or <c>null</c> once it has ended.</summary>
    public async Task<string?> ReadLineAsync(CancellationToken cancellationToken)
    {
        if (await lines.Reader.WaitToReadAsync(cancellationToken) && lines.Reader.TryRead(out string? line))
        {
            return line;
        }

        return null;
    }

    /// <summary>Waits for the process to end (and its output to be read) and returns its exit code.</summary>
    /// <exception cref="TimeoutException">It was still running after <paramref name="timeout"/>.</exception>
    public async Task<int> WaitForExitAsync(TimeSpan timeout)
    {
        using var cts = new CancellationTokenSource(timeout);
        try
        {
            await process.WaitForExitAsync(cts.Token);
            await errorClosed.Task.WaitAsync(cts.Token);
        }
        catch (OperationCanceledException)
        {
            throw new TimeoutException($"{Description} was still running after {timeout.TotalSeconds:0.#} s. Its errors: {Error}");
        }

        return process.ExitCode;
    }

    public async ValueTask DisposeAsync()
    {
        KillIfRunning();
        try
        {
            await process.WaitForExitAsync().WaitAsync(ExitGrace);
        }
        catch (TimeoutException)
        {
            // Killed and still not gone: nothing more a test can do.
        }

        process.Dispose();
    }

    public void Dispose()
    {
        KillIfRunning();
        process.WaitForExit(ExitGrace);
        process.Dispose();
    }

    private void KillIfRunning()
    {
        try
        {
            if (!process.HasExited)
            {
                process.Kill(entireProcessTree: true);
            }
        }
        catch (InvalidOperationException)
        {
            // It ended meanwhile.
        }
    }
}

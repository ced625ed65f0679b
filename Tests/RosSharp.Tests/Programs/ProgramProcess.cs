namespace RosSharp.Tests.Programs;

using System;
using System.Collections.Concurrent;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;

/// <summary>One of the solution's console programs, run as a real process with <c>dotnet</c>, its output captured line by line.</summary>
public sealed class ProgramProcess : IAsyncDisposable
{
    private readonly Process process;
    private readonly ConcurrentQueue<string> output = new();
    private readonly ConcurrentQueue<string> errors = new();
    private readonly TaskCompletionSource<bool> exited = new(TaskCreationOptions.RunContinuationsAsynchronously);

    private ProgramProcess(Process process)
    {
        this.process = process;
    }

    public string[] Output => output.ToArray();

    public string[] Errors => errors.ToArray();

    public string AllText => string.Join('\n', Output.Concat(Errors));

    /// <summary>Starts <c>dotnet &lt;program&gt;.dll args</c>, the program built beside this test run.</summary>
    public static ProgramProcess Start(string project, string program, params string[] args)
    {
        var start = new ProcessStartInfo("dotnet")
        {
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            RedirectStandardInput = true,
            UseShellExecute = false,
        };
        start.ArgumentList.Add(PathOf(project, program));
        foreach (string arg in args)
        {
            start.ArgumentList.Add(arg);
        }

        var process = new Process { StartInfo = start, EnableRaisingEvents = true };
        var running = new ProgramProcess(process);
        process.OutputDataReceived += (_, e) =>
        {
            if (e.Data is not null)
            {
                running.output.Enqueue(e.Data);
            }
        };
        process.ErrorDataReceived += (_, e) =>
        {
            if (e.Data is not null)
            {
                running.errors.Enqueue(e.Data);
            }
        };
        process.Exited += (_, _) => running.exited.TrySetResult(true);
        process.Start();
        process.BeginOutputReadLine();
        process.BeginErrorReadLine();
        return running;
    }

    /// <summary>Waits for the program to exit and returns its exit code; fails the test after <paramref name="timeout"/>.</summary>
    public async Task<int> ExitCodeAsync(TimeSpan timeout)
    {
        try
        {
            await exited.Task.WaitAsync(timeout);
        }
        catch (TimeoutException)
        {
            throw new TimeoutException($"The program did not exit within {timeout.TotalSeconds} s. Output:\n{AllText}");
        }

        // Exited can fire before the last redirected lines are read; this waits for them.
        process.WaitForExit();
        return process.ExitCode;
    }

    /// <summary>Waits until a line of standard output satisfies <paramref name="match"/>, and returns it.</summary>
    public async Task<string> WaitForLineAsync(Func<string, bool> match, TimeSpan timeout)
    {
        using var limit = new CancellationTokenSource(timeout);
        while (!limit.IsCancellationRequested)
        {
            string? line = output.FirstOrDefault(match);
            if (line is not null)
            {
                return line;
            }

            if (exited.Task.IsCompleted)
            {
                break;
            }

            await Task.Delay(20);
        }

        throw new TimeoutException($"No matching line within {timeout.TotalSeconds} s. Output:\n{AllText}");
    }

    /// <summary>Asks the program to stop as Ctrl+C or SIGTERM would.</summary>
    public void Terminate()
    {
        if (!process.HasExited)
        {
            // SIGTERM: the programs stop cleanly on it.
            _ = Process.Start("kill", new[] { "-TERM", process.Id.ToString(System.Globalization.CultureInfo.InvariantCulture) });
        }
    }

    public async ValueTask DisposeAsync()
    {
        if (!process.HasExited)
        {
            process.Kill(entireProcessTree: true);
            await exited.Task.WaitAsync(TimeSpan.FromSeconds(10));
        }

        process.Dispose();
    }

    private static string PathOf(string project, string program)
    {
        // Tests/RosSharp.Tests/bin/<Configuration>/net10.0 → the same configuration of the program.
        var testOutput = new DirectoryInfo(AppContext.BaseDirectory.TrimEnd(Path.DirectorySeparatorChar));
        string framework = testOutput.Name;
        string configuration = testOutput.Parent!.Name;
        DirectoryInfo? root = testOutput;
        while (root is not null && !File.Exists(Path.Combine(root.FullName, "RosSharp.sln")))
        {
            root = root.Parent;
        }

        if (root is null)
        {
            throw new InvalidOperationException("RosSharp.sln not found above " + AppContext.BaseDirectory);
        }

        string path = Path.Combine(root.FullName, project, "bin", configuration, framework, program + ".dll");
        return File.Exists(path) ? path : throw new FileNotFoundException($"{program} is not built at {path}; the test project references it so it should be.", path);
    }
}

namespace RosSharp.Tests.Programs;

using System;
using System.Collections.Concurrent;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// One of the solution's console programs, run as a real process with <c>dotnet</c> through the
/// tests' <see cref="ChildProcess"/>, with its output kept line by line for assertions.
/// </summary>
public sealed class ProgramProcess : IAsyncDisposable
{
    private readonly ChildProcess child;
    private readonly ConcurrentQueue<string> output = new();
    private readonly Task pumped;

    private ProgramProcess(ChildProcess child)
    {
        this.child = child;
        pumped = PumpAsync();
    }

    public string[] Output => output.ToArray();

    public string[] Errors => child.Error.Split('\n', StringSplitOptions.RemoveEmptyEntries).Select(line => line.TrimEnd('\r')).ToArray();

    public string AllText => string.Join('\n', Output.Concat(Errors));

    /// <summary>Starts <c>dotnet &lt;program&gt;.dll args</c>, the program built beside this test run.</summary>
    public static ProgramProcess Start(string project, string program, params string[] args) =>
        StartWith(null, project, program, args);

    /// <summary>As <see cref="Start"/>, with variables added to the program's environment.</summary>
    public static ProgramProcess StartWith(System.Collections.Generic.IReadOnlyDictionary<string, string>? environment, string project, string program, params string[] args) =>
        new(ChildProcess.Start(Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet", new[] { PathOf(project, program) }.Concat(args), environment: environment));

    /// <summary>Whether the program is still running.</summary>
    public bool IsRunning => !child.HasExited;

    /// <summary>Waits for the program to exit and returns its exit code; fails the test after <paramref name="timeout"/>.</summary>
    public async Task<int> ExitCodeAsync(TimeSpan timeout)
    {
        try
        {
            await pumped.WaitAsync(timeout);
            return await child.WaitForExitAsync(timeout);
        }
        catch (TimeoutException)
        {
            throw new TimeoutException($"The program did not exit within {timeout.TotalSeconds} s. Output:\n{AllText}");
        }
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

            if (pumped.IsCompleted)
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
        if (!child.HasExited)
        {
            // SIGTERM: the programs stop cleanly on it.
            _ = Process.Start("kill", new[] { "-TERM", child.Id.ToString(System.Globalization.CultureInfo.InvariantCulture) });
        }
    }

    public async ValueTask DisposeAsync() => await child.DisposeAsync();

    private async Task PumpAsync()
    {
        while (await child.ReadLineAsync(CancellationToken.None) is { } line)
        {
            output.Enqueue(line);
        }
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

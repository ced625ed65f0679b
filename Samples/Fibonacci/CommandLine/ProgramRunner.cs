namespace RosSharp.Samples.Fibonacci.CommandLine;

using System;
using System.CommandLine;
using System.Linq;
using System.Threading.Tasks;

/// <summary>Runs a program's root command with the conventions of all three programs: usage errors are one line on standard error and exit code 2.</summary>
public static class ProgramRunner
{
    /// <summary>The exit code for usage errors, an unreachable bridge and timeouts.</summary>
    public const int UsageOrConnectionError = 2;

    /// <summary>Parses <paramref name="args"/> and runs <paramref name="command"/>.</summary>
    public static async Task<int> RunAsync(RootCommand command, string[] args)
    {
        ParseResult parsed = command.Parse(args);
        if (parsed.Errors.Count > 0)
        {
            // System.CommandLine spreads some messages over lines; one line each is easier to read and to parse.
            foreach (var error in parsed.Errors)
            {
                Console.Error.WriteLine("error: " + string.Join(" ", error.Message.Split('\n').Select(part => part.Trim())));
            }

            Console.Error.WriteLine($"Try '{command.Name} --help'.");
            return UsageOrConnectionError;
        }

        return await parsed.InvokeAsync().ConfigureAwait(false);
    }
}

namespace RosSharp.Samples.Fibonacci.CommandLine;

using System;
using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Abstractions;

/// <summary>
/// The programs' logging: quiet unless <c>--verbose</c>, then every level from Debug up, one line
/// each, on standard error, so standard output keeps only the reference lines scripts parse.
/// </summary>
/// <example>
/// <code>
/// using ILoggerFactory logging = ConsoleLogging.Create(parsed.GetValue(connection.Verbose));
/// await using RosSocket socket = connection.CreateSocket(parsed, logging);
/// </code>
/// </example>
public static class ConsoleLogging
{
    /// <summary>The category of the connection's own lines.</summary>
    public const string SocketCategory = "RosSharp.RosSocket";

    /// <summary>
    /// A logger factory for <paramref name="verbose"/>: when <c>false</c>, one that logs nothing.
    /// Dispose it before the program exits: the console logger writes from a queue, and disposing
    /// it writes out what is still queued.
    /// </summary>
    public static ILoggerFactory Create(bool verbose) =>
        verbose ? LoggerFactory.Create(builder => Configure(builder)) : NullLoggerFactory.Instance;

    /// <summary>Adds the verbose console logging to <paramref name="builder"/>.</summary>
    public static void Configure(ILoggingBuilder builder)
    {
        ArgumentNullException.ThrowIfNull(builder);
        builder.SetMinimumLevel(LogLevel.Debug);

        // Every level to standard error: standard output is the program's result, not its diary.
        builder.AddConsole(options => options.LogToStandardErrorThreshold = LogLevel.Trace);
        builder.AddSimpleConsole(options =>
        {
            options.SingleLine = true;
            options.TimestampFormat = "HH:mm:ss.fff ";
        });
    }
}

namespace RosSharp.RosBridgeClient;

using System;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeClient.Internal;

/// <summary>
/// Where a socket and the layers on it write their log lines: the user's <see cref="ILogger"/>,
/// the ROS#-style <see cref="Log"/> delegate, either or both. A sink that throws is ignored.
/// </summary>
internal sealed class LogSink
{
    private readonly ILogger? logger;
    private readonly Log? log;
    private readonly RepeatLimiter repeats;

    /// <summary>A sink writing to either or both of <paramref name="logger"/> and <paramref name="log"/>.</summary>
    public LogSink(ILogger? logger, Log? log)
        : this(logger, log, new RepeatLimiter(RepeatLimiter.DefaultInterval))
    {
    }

    internal LogSink(ILogger? logger, Log? log, RepeatLimiter repeats)
    {
        this.logger = logger;
        this.log = log;
        this.repeats = repeats;
    }

    /// <summary>Writes a debug line (to the <see cref="ILogger"/> only).</summary>
    public void Debug(string message)
    {
        if (logger?.IsEnabled(LogLevel.Debug) == true)
        {
            Write(LogLevel.Debug, message, null);
        }
    }

    /// <summary>Writes an information line.</summary>
    public void Info(string message) => Write(LogLevel.Information, message, null);

    /// <summary>Writes a warning.</summary>
    public void Warn(string message, Exception? exception = null) => Write(LogLevel.Warning, message, exception);

    /// <summary>
    /// Writes a warning that input from the peer can repeat without bound, rate-limited per
    /// <paramref name="kind"/> (a stable name of the call site, not the varying text).
    /// </summary>
    internal void WarnRepeated(string kind, string message) => WriteRepeated(LogLevel.Warning, kind, message);

    /// <summary>
    /// Writes a line at <paramref name="level"/> that the peer can repeat without bound, rate-limited
    /// per <paramref name="kind"/> as <see cref="WarnRepeated"/> is; the summary of those held back
    /// goes out at the same level.
    /// </summary>
    internal void WriteRepeated(LogLevel level, string kind, string message)
    {
        if (repeats.Admit(kind, out string? summary))
        {
            if (summary is not null)
            {
                Write(level, summary, null);
            }

            Write(level, message, null);
        }
    }

    /// <summary>Writes the summaries of rate-limited warnings still held back, so their count is not lost at close.</summary>
    internal void FlushRepeated()
    {
        foreach (string summary in repeats.Flush())
        {
            Write(LogLevel.Warning, summary, null);
        }
    }

    /// <summary>Writes an error.</summary>
    public void Error(string message, Exception? exception = null) => Write(LogLevel.Error, message, exception);

    private void Write(LogLevel level, string message, Exception? exception)
    {
#pragma warning disable CA1848, CA2254 // Messages are built once per event; the template form buys nothing here.
        logger?.Log(level, exception, message);
#pragma warning restore CA1848, CA2254
        if (log is not null && level >= LogLevel.Information)
        {
            try
            {
                log(exception is null ? message : message + " " + exception.Message);
            }
#pragma warning disable CA1031 // A broken log sink must not break the socket.
            catch
#pragma warning restore CA1031
            {
            }
        }
    }
}

namespace RosSharp.RosBridgeClient.Internal;

using System;
using Microsoft.Extensions.Logging;

/// <summary>Sends a socket's log lines to the user's <see cref="ILogger"/> and <see cref="Log"/> delegate, either or both.</summary>
internal sealed class SocketLog
{
    private readonly ILogger? logger;
    private readonly Log? log;

    public SocketLog(ILogger? logger, Log? log)
    {
        this.logger = logger;
        this.log = log;
    }

    public void Debug(string message)
    {
        if (logger?.IsEnabled(LogLevel.Debug) == true)
        {
            Write(LogLevel.Debug, message, null);
        }
    }

    public void Info(string message) => Write(LogLevel.Information, message, null);

    public void Warn(string message, Exception? exception = null) => Write(LogLevel.Warning, message, exception);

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

namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.Bridge;

/// <summary>A bridge started for one test with its warnings recorded, for tests that assert a refusal was logged.</summary>
internal sealed class LoggedBridge : IAsyncDisposable
{
    private readonly RecordingLoggerProvider log;
    private readonly ILoggerFactory loggers;

    private LoggedBridge(RosBridgeServer server, RecordingLoggerProvider log, ILoggerFactory loggers)
    {
        Server = server;
        this.log = log;
        this.loggers = loggers;
    }

    public RosBridgeServer Server { get; }

    public Uri Uri => Server.Uri;

    public IEnumerable<string> Warnings => log.Warnings;

    /// <summary>Starts a bridge with <paramref name="options"/>, logging to a recorder.</summary>
    public static async Task<LoggedBridge> StartAsync(RosBridgeServerOptions options)
    {
        var log = new RecordingLoggerProvider();
        ILoggerFactory loggers = LoggerFactory.Create(logging => logging.AddProvider(log));
        try
        {
            return new LoggedBridge(await RosBridgeServer.StartAsync(options with { LoggerFactory = loggers }), log, loggers);
        }
        catch
        {
            loggers.Dispose();
            throw;
        }
    }

    public async ValueTask DisposeAsync()
    {
        await Server.DisposeAsync();
        loggers.Dispose();
    }
}

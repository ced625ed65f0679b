namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Concurrent;
using Microsoft.Extensions.Logging;

/// <summary>Keeps every error the bridge logs, so a fixture can fail when the bridge hit a fault no test asserted on.</summary>
internal sealed class RecordingLoggerProvider : ILoggerProvider
{
    public ConcurrentQueue<string> Errors { get; } = new();

    /// <summary>Every warning, for tests that assert a refusal was logged.</summary>
    public ConcurrentQueue<string> Warnings { get; } = new();

    public ILogger CreateLogger(string categoryName) => new Recorder(this, categoryName);

    public void Dispose()
    {
    }

    private sealed class Recorder : ILogger
    {
        private readonly RecordingLoggerProvider owner;
        private readonly string category;

        public Recorder(RecordingLoggerProvider owner, string category)
        {
            this.owner = owner;
            this.category = category;
        }

        public IDisposable? BeginScope<TState>(TState state)
            where TState : notnull => null;

        public bool IsEnabled(LogLevel logLevel) => logLevel >= LogLevel.Warning;

        public void Log<TState>(LogLevel logLevel, EventId eventId, TState state, Exception? exception, Func<TState, Exception?, string> formatter)
        {
            if (logLevel >= LogLevel.Error)
            {
                owner.Errors.Enqueue($"{category}: {formatter(state, exception)} {exception}");
            }
            else if (logLevel == LogLevel.Warning)
            {
                owner.Warnings.Enqueue($"{category}: {formatter(state, exception)}");
            }
        }
    }
}

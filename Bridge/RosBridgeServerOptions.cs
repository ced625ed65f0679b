namespace RosSharp.Bridge;

using System;
using Microsoft.Extensions.Logging;

/// <summary>How a <see cref="RosBridgeServer"/> listens and behaves. Immutable; derive variants with <c>with</c>.</summary>
public sealed record RosBridgeServerOptions
{
    /// <summary>The defaults: <c>127.0.0.1:9090</c>, messages up to 64 MiB, no logging.</summary>
    public static RosBridgeServerOptions Default { get; } = new();

    /// <summary>
    /// The address to listen on: an IP address (<c>127.0.0.1</c>, <c>0.0.0.0</c>, <c>::1</c>) or
    /// <c>localhost</c>. Loopback unless set, so a bridge started for tests or demos is not
    /// reachable from the network.
    /// </summary>
    public string Host { get; init; } = "127.0.0.1";

    /// <summary>The TCP port; 0 lets the operating system choose one, which <see cref="RosBridgeServer.Uri"/> then reports.</summary>
    public int Port { get; init; } = 9090;

    /// <summary>
    /// The largest message, in bytes, the bridge accepts from a client; a larger one is refused
    /// with a <c>status</c> error and the connection stays open. It bounds reassembled
    /// <c>fragment</c> series too.
    /// </summary>
    public long MaxMessageSize { get; init; } = 64L * 1024 * 1024;

    /// <summary>How long an incomplete <c>fragment</c> series is kept before it is dropped.</summary>
    public TimeSpan FragmentTimeout { get; init; } = TimeSpan.FromSeconds(30);

    /// <summary>The logger for the bridge's own lines (connections, errors). When unset, one is made from <see cref="LoggerFactory"/>.</summary>
    public ILogger? Logger { get; init; }

    /// <summary>A logger factory for the bridge and its web host (Kestrel); no logging unless set.</summary>
    public ILoggerFactory? LoggerFactory { get; init; }
}

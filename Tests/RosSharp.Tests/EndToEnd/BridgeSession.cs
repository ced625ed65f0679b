namespace RosSharp.Tests.EndToEnd;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Bridge;

/// <summary>An embedded bridge on an OS-assigned port and the sockets (and other resources) a test opens on it, all closed together.</summary>
public sealed class BridgeSession : IAsyncDisposable
{
    private static int nextName;
    private readonly List<IAsyncDisposable> owned = new();
    private readonly RecordingLoggerProvider log;
    private readonly ILoggerFactory loggers;

    private BridgeSession(RosBridgeServer bridge, RecordingLoggerProvider log, ILoggerFactory loggers)
    {
        Bridge = bridge;
        this.log = log;
        this.loggers = loggers;
    }

    public RosBridgeServer Bridge { get; }

    /// <summary>The errors the bridge has logged; a bridge that met nothing unexpected logs none.</summary>
    public IReadOnlyCollection<string> BridgeErrors => log.Errors;

    /// <param name="rosapi">Whether the bridge answers <c>/rosapi/action_servers</c>; off, it is a bridge without rosapi.</param>
    public static async Task<BridgeSession> StartAsync(bool rosapi = true)
    {
        var log = new RecordingLoggerProvider();
        ILoggerFactory loggers = LoggerFactory.Create(logging => logging.AddProvider(log));
        var bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, LoggerFactory = loggers, Rosapi = rosapi }, CancellationToken.None);
        return new BridgeSession(bridge, log, loggers);
    }

    /// <summary>An action or topic name no other test uses.</summary>
    public static string UniqueName(string stem) => $"/{stem}_{Interlocked.Increment(ref nextName)}_{Guid.NewGuid().ToString("N").Substring(0, 8)}";

    /// <summary>A socket to the bridge, connected; <paramref name="log"/>, if given, receives its log lines.</summary>
    public async Task<RosSocket> ConnectAsync(ISerializer? serializer = null, bool websocketSharp = false, Log? log = null)
    {
        IProtocol protocol = websocketSharp ? new WebSocketSharpProtocol(Bridge.Uri) : new WebSocketNetProtocol(Bridge.Uri);
        var socket = Own(new RosSocket(protocol, RosSocketOptions.Default with { Serializer = serializer ?? MicrosoftSerializer.Instance, AutoConnect = false, Log = log }));
        await socket.ConnectAsync().WaitAsync(TimeSpan.FromSeconds(10));
        return socket;
    }

    /// <summary>Ends <paramref name="resource"/> with the session, before the bridge; the last owned is ended first.</summary>
    public T Own<T>(T resource)
        where T : IAsyncDisposable
    {
        lock (owned)
        {
            owned.Add(resource);
        }

        return resource;
    }

    public async ValueTask DisposeAsync()
    {
        IAsyncDisposable[] open;
        lock (owned)
        {
            open = owned.ToArray();
        }

        for (int i = open.Length - 1; i >= 0; i--)
        {
            await open[i].DisposeAsync();
        }

        await Bridge.DisposeAsync();
        loggers.Dispose();
    }
}

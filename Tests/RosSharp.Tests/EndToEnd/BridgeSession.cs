namespace RosSharp.Tests.EndToEnd;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>An embedded bridge on an OS-assigned port and the sockets a test opens on it, all closed together.</summary>
public sealed class BridgeSession : IAsyncDisposable
{
    private static int nextName;
    private readonly List<RosSocket> sockets = new();

    private BridgeSession(RosBridgeServer bridge)
    {
        Bridge = bridge;
    }

    public RosBridgeServer Bridge { get; }

    public static async Task<BridgeSession> StartAsync() =>
        new(await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 }, CancellationToken.None));

    /// <summary>An action or topic name no other test uses.</summary>
    public static string UniqueName(string stem) => $"/{stem}_{Interlocked.Increment(ref nextName)}_{Guid.NewGuid().ToString("N").Substring(0, 8)}";

    public async Task<RosSocket> ConnectAsync(ISerializer? serializer = null, bool websocketSharp = false)
    {
        IProtocol protocol = websocketSharp ? new WebSocketSharpProtocol(Bridge.Uri) : new WebSocketNetProtocol(Bridge.Uri);
        var socket = new RosSocket(protocol, RosSocketOptions.Default with { Serializer = serializer ?? MicrosoftSerializer.Instance, AutoConnect = false });
        lock (sockets)
        {
            sockets.Add(socket);
        }

        await socket.ConnectAsync().WaitAsync(TimeSpan.FromSeconds(10));
        return socket;
    }

    public async ValueTask DisposeAsync()
    {
        RosSocket[] open;
        lock (sockets)
        {
            open = sockets.ToArray();
        }

        foreach (RosSocket socket in open)
        {
            await socket.DisposeAsync();
        }

        await Bridge.DisposeAsync();
    }
}

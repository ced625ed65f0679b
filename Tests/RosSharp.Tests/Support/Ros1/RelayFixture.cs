namespace RosSharp.Tests.Support.Ros1;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using Xunit;

/// <summary>One embedded bridge per test class (the real relay, with its type checks), and connected sockets to it that are closed afterwards.</summary>
public sealed class RelayFixture : IAsyncLifetime
{
    private static int nextAction;
    private readonly ConcurrentBag<RosSocket> sockets = new();

    public RosBridgeServer Relay { get; private set; } = null!;

    /// <summary>Every line any socket of this fixture logged, errors included.</summary>
    public ConcurrentQueue<string> LogLines { get; } = new();

    /// <summary>An action name no other test uses.</summary>
    public static string UniqueActionName(string what) => $"/test_{what}_{Interlocked.Increment(ref nextAction)}";

    public async Task<RosSocket> ConnectAsync()
    {
        var socket = new RosSocket(
            new WebSocketNetProtocol(Relay.Uri),
            RosSocketOptions.Default with { Log = line => LogLines.Enqueue(line) });
        sockets.Add(socket);
        await socket.ConnectAsync().WaitAsync(TimeSpan.FromSeconds(10));
        return socket;
    }

    public bool Logged(string text) => LogLines.Any(line => line.Contains(text, StringComparison.Ordinal));

    public async Task InitializeAsync() => Relay = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 }, CancellationToken.None);

    public async Task DisposeAsync()
    {
        foreach (RosSocket socket in sockets)
        {
            await socket.DisposeAsync();
        }

        await Relay.DisposeAsync();
    }
}

namespace RosSharp.Tests.Interop;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.EndToEnd;
using Xunit;

/// <summary>
/// What one interop test works in: an embedded bridge with its sockets, a name no other test
/// uses, and the roslibjs peers started against it, all ended together.
/// </summary>
internal sealed class InteropSession : IAsyncDisposable
{
    private InteropSession(BridgeSession bridge, string name)
    {
        Bridge = bridge;
        Name = name;
    }

    public BridgeSession Bridge { get; }

    /// <summary>A topic, service or action name unique to this test.</summary>
    public string Name { get; }

    public static async Task<InteropSession> StartAsync(string stem) =>
        new(await BridgeSession.StartAsync(), BridgeSession.UniqueName(stem));

    /// <summary>A RosSocket connected to the bridge.</summary>
    public Task<RosSocket> ConnectAsync() => Bridge.ConnectAsync();

    /// <summary>Starts a roslibjs peer against the bridge.</summary>
    public async Task<NodePeer> StartPeerAsync(string script, params string[] arguments) =>
        Bridge.Own(await NodePeer.StartAsync(script, Bridge.Bridge.Uri, arguments));

    /// <summary>
    /// Starts a peer that offers something and waits for its <c>ready</c>: what it offers has made
    /// a round trip through the bridge, so nothing sent from another connection can overtake it.
    /// </summary>
    public async Task<NodePeer> StartReadyPeerAsync(string script, params string[] arguments)
    {
        NodePeer peer = await StartPeerAsync(script, arguments);
        await peer.NextAsync("ready");
        return peer;
    }

    /// <summary>Runs a peer until its <paramref name="last"/> event, expects it to exit cleanly then, and returns its events.</summary>
    public async Task<List<JsonElement>> RunPeerAsync(string script, string last, params string[] arguments)
    {
        NodePeer peer = await StartPeerAsync(script, arguments);
        List<JsonElement> events = await peer.ReadThroughAsync(last);
        await peer.ExitsCleanlyAsync();
        return events;
    }

    /// <summary>
    /// Starts one of our Fibonacci servers (<paramref name="start"/> gets the socket and the log,
    /// and starts it), and returns what it logs.
    /// </summary>
    public async Task<ConcurrentQueue<string>> StartFibonacciServerAsync(Action<RosSocket, Log> start)
    {
        RosSocket socket = await ConnectAsync();
        var log = new ConcurrentQueue<string>();
        start(socket, log.Enqueue);
        // roslibjs's goal comes on another connection: it must not overtake what the server set up.
        await socket.PingAsync();
        return log;
    }

    /// <summary>Fails the test if the bridge logged an error: it met something it did not expect.</summary>
    public void AssertBridgeLoggedNoErrors() => Assert.Empty(Bridge.BridgeErrors);

    public ValueTask DisposeAsync() => Bridge.DisposeAsync();
}

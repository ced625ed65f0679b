namespace RosSharp.Tests.Support;

using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using Xunit.Abstractions;

/// <summary>A <see cref="LoopbackBridge"/> and a <see cref="RosSocket"/> connected to it, disposed together.</summary>
public sealed class LoopbackSession : System.IAsyncDisposable
{
    private LoopbackSession(LoopbackBridge bridge, RosSocket socket)
    {
        Bridge = bridge;
        Socket = socket;
    }

    /// <summary>The server side.</summary>
    public LoopbackBridge Bridge { get; }

    /// <summary>The client, connected.</summary>
    public RosSocket Socket { get; }

    /// <summary>Starts a bridge and connects a socket on <paramref name="transport"/> with <paramref name="serializer"/> (and options <paramref name="adjust"/> changes) to it.</summary>
    public static async Task<LoopbackSession> StartAsync(string transport, string serializer, ITestOutputHelper? output, System.Func<RosSocketOptions, RosSocketOptions>? adjust = null)
    {
        LoopbackBridge bridge = await LoopbackBridge.StartAsync().ConfigureAwait(false);
        try
        {
            return new LoopbackSession(bridge, await TestTransports.ConnectAsync(transport, serializer, bridge.Uri, output, adjust).ConfigureAwait(false));
        }
        catch
        {
            await bridge.DisposeAsync().ConfigureAwait(false);
            throw;
        }
    }

    /// <summary>Lets a test write <c>(LoopbackBridge bridge, RosSocket socket) = session;</c>.</summary>
    public void Deconstruct(out LoopbackBridge bridge, out RosSocket socket)
    {
        bridge = Bridge;
        socket = Socket;
    }

    /// <summary>Closes the socket, then stops the bridge.</summary>
    public async System.Threading.Tasks.ValueTask DisposeAsync()
    {
        await Socket.DisposeAsync().ConfigureAwait(false);
        await Bridge.DisposeAsync().ConfigureAwait(false);
    }
}

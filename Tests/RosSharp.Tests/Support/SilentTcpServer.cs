namespace RosSharp.Tests.Support;

using System;
using System.Collections.Generic;
using System.Net;
using System.Net.Sockets;
using System.Threading.Tasks;

/// <summary>
/// Accepts TCP connections on 127.0.0.1 and never answers the WebSocket handshake, so a client's
/// connect can only end by its own timeout.
/// </summary>
public sealed class SilentTcpServer : IDisposable
{
    private readonly TcpListener listener = new(IPAddress.Loopback, 0);
    private readonly List<TcpClient> accepted = new();

    /// <summary>Starts listening at a port the OS picks.</summary>
    public SilentTcpServer()
    {
        listener.Start();
        _ = AcceptLoopAsync();
    }

    /// <summary>The address to connect to.</summary>
    public Uri Uri => new($"ws://127.0.0.1:{((IPEndPoint)listener.LocalEndpoint).Port}/");

    /// <summary>A <c>ws://</c> address on 127.0.0.1 where nothing listens: connecting to it is refused.</summary>
    public static Uri ClosedPortUri()
    {
        var probe = new TcpListener(IPAddress.Loopback, 0);
        probe.Start();
        int port = ((IPEndPoint)probe.LocalEndpoint).Port;
        probe.Stop();
        return new Uri($"ws://127.0.0.1:{port}/");
    }

    /// <summary>Closes the accepted connections and stops listening.</summary>
    public void Dispose()
    {
        listener.Stop();
        lock (accepted)
        {
            accepted.ForEach(c => c.Dispose());
        }
    }

    private async Task AcceptLoopAsync()
    {
        try
        {
            while (true)
            {
                TcpClient client = await listener.AcceptTcpClientAsync().ConfigureAwait(false);
                lock (accepted)
                {
                    accepted.Add(client);
                }
            }
        }
        catch (Exception e) when (e is SocketException or ObjectDisposedException or InvalidOperationException)
        {
            // Stopped.
        }
    }
}

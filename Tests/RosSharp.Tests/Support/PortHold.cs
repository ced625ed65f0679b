namespace RosSharp.Tests.Support;

using System;
using System.Net;
using System.Net.Sockets;

/// <summary>
/// Keeps a loopback port bound, and not listening, while a test's server on it is down: a
/// connection to it is refused as to a stopped server, and no other test's server, asking the OS
/// for any free port, is handed this one meanwhile and answers the reconnecting client instead.
/// </summary>
public sealed class PortHold : IDisposable
{
    private readonly Socket socket;

    private PortHold(Socket socket) => this.socket = socket;

    /// <summary>Binds <paramref name="port"/> on 127.0.0.1 until disposed.</summary>
    public static PortHold Take(int port)
    {
        var socket = new Socket(AddressFamily.InterNetwork, SocketType.Stream, ProtocolType.Tcp);
        try
        {
            socket.Bind(new IPEndPoint(IPAddress.Loopback, port));
            return new PortHold(socket);
        }
        catch
        {
            socket.Dispose();
            throw;
        }
    }

    /// <summary>Lets the port go, for the test's server to listen on it again.</summary>
    public void Dispose() => socket.Dispose();
}

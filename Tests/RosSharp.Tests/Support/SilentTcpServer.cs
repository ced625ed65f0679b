namespace RosSharp.Tests.Support;

using System;
using System.Collections.Generic;
using System.IO;
using System.Net;
using System.Net.Sockets;
using System.Security.Cryptography;
using System.Text;
using System.Threading.Tasks;

/// <summary>
/// Accepts TCP connections on 127.0.0.1 and never answers the WebSocket handshake, so a client's
/// connect can only end by its own timeout; or, made with <c>answerHandshake</c>, completes the
/// handshake and then goes silent: it reads and ignores every frame, pings included, and never
/// sends one nor closes, as a hung server does.
/// </summary>
public sealed class SilentTcpServer : IDisposable
{
    private readonly TcpListener listener = new(IPAddress.Loopback, 0);
    private readonly List<TcpClient> accepted = new();
    private readonly List<Task> ended = new();
    private readonly bool answerHandshake;
    private readonly Task firstHandshakeAfter;

    /// <summary>Starts listening at a port the OS picks.</summary>
    /// <param name="answerHandshake">Whether each connection gets its WebSocket handshake answered before the silence.</param>
    /// <param name="firstHandshakeAfter">With <paramref name="answerHandshake"/>: the first connection's handshake is answered only once this completes, the later ones at once.</param>
    public SilentTcpServer(bool answerHandshake = false, Task? firstHandshakeAfter = null)
    {
        this.answerHandshake = answerHandshake;
        this.firstHandshakeAfter = firstHandshakeAfter ?? Task.CompletedTask;
        listener.Start();
        _ = AcceptLoopAsync();
    }

    /// <summary>How many connections have been accepted so far.</summary>
    public int AcceptedCount
    {
        get
        {
            lock (accepted)
            {
                return accepted.Count;
            }
        }
    }

    /// <summary>Completes when the client ends the answered connection accepted <paramref name="index"/>th (from 0).</summary>
    public Task EndOf(int index)
    {
        lock (accepted)
        {
            return ended[index];
        }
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
                    if (answerHandshake)
                    {
                        ended.Add(AnswerThenIgnoreAsync(client.GetStream(), accepted.Count == 1 ? firstHandshakeAfter : Task.CompletedTask));
                    }
                }
            }
        }
        catch (Exception e) when (e is SocketException or ObjectDisposedException or InvalidOperationException)
        {
            // Stopped.
        }
    }

    /// <summary>Answers the HTTP upgrade with 101 (RFC 6455 §4.2.2), then reads and drops everything.</summary>
    private static async Task AnswerThenIgnoreAsync(NetworkStream stream, Task answerAfter)
    {
        try
        {
            await answerAfter.ConfigureAwait(false);
            var request = new StringBuilder();
            byte[] buffer = new byte[4096];
            while (!request.ToString().Contains("\r\n\r\n", StringComparison.Ordinal))
            {
                int read = await stream.ReadAsync(buffer).ConfigureAwait(false);
                if (read == 0)
                {
                    return;
                }

                request.Append(Encoding.ASCII.GetString(buffer, 0, read));
            }

            string key = "";
            foreach (string line in request.ToString().Split("\r\n"))
            {
                if (line.StartsWith("Sec-WebSocket-Key:", StringComparison.OrdinalIgnoreCase))
                {
                    key = line.Substring("Sec-WebSocket-Key:".Length).Trim();
                }
            }

            string accept = Convert.ToBase64String(SHA1.HashData(Encoding.ASCII.GetBytes(key + "258EAFA5-E914-47DA-95CA-C5AB0DC85B11")));
            string response = "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Accept: " + accept + "\r\n\r\n";
            await stream.WriteAsync(Encoding.ASCII.GetBytes(response)).ConfigureAwait(false);
            while (await stream.ReadAsync(buffer).ConfigureAwait(false) > 0)
            {
                // Silence: frames, pings and close frames alike go unanswered.
            }
        }
        catch (Exception e) when (e is IOException or ObjectDisposedException or SocketException)
        {
            // The client or the test went away.
        }
    }
}

namespace RosSharp.Tests.Support.Ros1;

using System;
using System.Collections.Concurrent;
using System.IO;
using System.Linq;
using System.Net;
using System.Net.WebSockets;
using System.Text.Json;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;
using Microsoft.AspNetCore.Builder;
using Microsoft.AspNetCore.Hosting;
using Microsoft.AspNetCore.Hosting.Server;
using Microsoft.AspNetCore.Hosting.Server.Features;
using Microsoft.AspNetCore.Http;
using Microsoft.Extensions.DependencyInjection;
using Microsoft.Extensions.Logging;

/// <summary>
/// A TEST-ONLY stand-in for rosbridge, just enough for actionlib over topics: it relays each
/// <c>publish</c> to every connection subscribed to that topic (the publisher included, as ROS
/// does) and ignores every other operation. It is not the project's bridge and checks nothing;
/// it exists so the ROS 1 tests run over real WebSockets and real <c>RosSocket</c>s.
/// </summary>
public sealed class TestTopicRelay : IAsyncDisposable
{
    private readonly WebApplication app;
    private readonly ConcurrentDictionary<Connection, byte> connections = new();

    private TestTopicRelay(WebApplication app)
    {
        this.app = app;
    }

    /// <summary>The address to give a <c>WebSocketNetProtocol</c>.</summary>
    public Uri Uri { get; private set; } = null!;

    /// <summary>Starts a relay on 127.0.0.1 with a port the OS picks.</summary>
    public static async Task<TestTopicRelay> StartAsync()
    {
        WebApplicationBuilder builder = WebApplication.CreateSlimBuilder();
        builder.Logging.ClearProviders();
        builder.WebHost.UseKestrel(kestrel => kestrel.Listen(IPAddress.Loopback, 0));
        WebApplication app = builder.Build();
        var relay = new TestTopicRelay(app);
        app.UseWebSockets();
        app.Run(relay.AcceptAsync);
        await app.StartAsync();
        string address = app.Services.GetRequiredService<IServer>().Features.Get<IServerAddressesFeature>()!.Addresses.Single();
        relay.Uri = new Uri(address.Replace("http://", "ws://", StringComparison.Ordinal));
        return relay;
    }

    /// <summary>Closes every connection, as a bridge going away would.</summary>
    public async Task DropAllConnectionsAsync()
    {
        foreach (Connection connection in connections.Keys)
        {
            await connection.AbortAsync();
        }
    }

    /// <inheritdoc />
    public async ValueTask DisposeAsync()
    {
        await DropAllConnectionsAsync();
        await app.StopAsync();
        await app.DisposeAsync();
    }

    private async Task AcceptAsync(HttpContext context)
    {
        if (!context.WebSockets.IsWebSocketRequest)
        {
            context.Response.StatusCode = StatusCodes.Status400BadRequest;
            return;
        }

        using WebSocket socket = await context.WebSockets.AcceptWebSocketAsync();
        var connection = new Connection(socket);
        connections[connection] = 0;
        Task writing = connection.WriteLoopAsync();
        try
        {
            while (await ReceiveAsync(socket, context.RequestAborted) is { } text)
            {
                Route(connection, text);
            }
        }
        catch (Exception e) when (e is WebSocketException or OperationCanceledException)
        {
            // The peer went away.
        }
        finally
        {
            connections.TryRemove(connection, out _);
            connection.Complete();
            await writing;
        }
    }

    private void Route(Connection from, byte[] text)
    {
        using JsonDocument document = JsonDocument.Parse(text);
        JsonElement root = document.RootElement;
        string op = root.GetProperty("op").GetString() ?? "";
        string topic = root.TryGetProperty("topic", out JsonElement t) ? t.GetString() ?? "" : "";
        switch (op)
        {
            case "subscribe":
                from.Topics[topic] = from.Topics.TryGetValue(topic, out int n) ? n + 1 : 1;
                break;
            case "unsubscribe":
                // One subscription of possibly several on this connection (two clients on one socket).
                if (from.Topics.TryGetValue(topic, out int count) && count > 1)
                {
                    from.Topics[topic] = count - 1;
                }
                else
                {
                    from.Topics.TryRemove(topic, out _);
                }

                break;
            case "publish":
                foreach (Connection to in connections.Keys.Where(c => c.Topics.ContainsKey(topic)))
                {
                    to.Send(text);
                }

                break;
        }
    }

    private static async Task<byte[]?> ReceiveAsync(WebSocket socket, CancellationToken cancellationToken)
    {
        using var message = new MemoryStream();
        var buffer = new byte[16 * 1024];
        while (true)
        {
            WebSocketReceiveResult received = await socket.ReceiveAsync(buffer, cancellationToken);
            if (received.MessageType == WebSocketMessageType.Close)
            {
                return null;
            }

            message.Write(buffer, 0, received.Count);
            if (received.EndOfMessage)
            {
                return message.ToArray();
            }
        }
    }

    private sealed class Connection
    {
        private readonly WebSocket socket;
        private readonly Channel<byte[]> outgoing = Channel.CreateUnbounded<byte[]>(new UnboundedChannelOptions { SingleReader = true });
        private volatile bool closing;
        private Task? writing;

        public Connection(WebSocket socket)
        {
            this.socket = socket;
        }

        public ConcurrentDictionary<string, int> Topics { get; } = new(StringComparer.Ordinal);

        public void Send(byte[] text) => outgoing.Writer.TryWrite(text);

        public void Complete() => outgoing.Writer.TryComplete();

        public Task AbortAsync()
        {
            // The writer sends the close after what is queued: a WebSocket allows one send at a time.
            closing = true;
            Complete();
            return writing ?? Task.CompletedTask;
        }

        public Task WriteLoopAsync() => writing = WriteAsync();

        private async Task WriteAsync()
        {
            try
            {
                await foreach (byte[] text in outgoing.Reader.ReadAllAsync())
                {
                    await socket.SendAsync(text, WebSocketMessageType.Text, endOfMessage: true, CancellationToken.None);
                }

                if (closing)
                {
                    await socket.CloseOutputAsync(WebSocketCloseStatus.EndpointUnavailable, "relay closing", CancellationToken.None);
                }
            }
            catch (Exception e) when (e is WebSocketException or InvalidOperationException or ObjectDisposedException)
            {
                // The peer went away.
            }
        }
    }
}

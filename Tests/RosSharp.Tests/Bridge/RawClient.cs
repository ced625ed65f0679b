namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.IO;
using System.Net;
using System.Net.Http;
using System.Net.Sockets;
using System.Net.WebSockets;
using System.Text;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;

/// <summary>A bare WebSocket client that speaks the rosbridge wire by hand, to send what RosSocket never would and to see exactly what the bridge sends.</summary>
internal sealed class RawClient : IAsyncDisposable
{
    private readonly ClientWebSocket socket = new();
    private readonly HttpMessageInvoker? invoker;
    private int probes;

    private RawClient(HttpMessageInvoker? invoker = null)
    {
        this.invoker = invoker;
    }

    public static async Task<RawClient> ConnectAsync(Uri uri)
    {
        var client = new RawClient();
        using var cts = new CancellationTokenSource(Wait.Default);
        await client.socket.ConnectAsync(uri, cts.Token);
        return client;
    }

    /// <summary>
    /// Connects from the local address <paramref name="local"/> (any of 127.0.0.0/8 on Linux), so
    /// the bridge sees a client from another address than the test's other sockets.
    /// </summary>
    public static async Task<RawClient> ConnectFromAsync(Uri uri, IPAddress local)
    {
        var handler = new SocketsHttpHandler
        {
            ConnectCallback = async (context, cancellationToken) =>
            {
                var tcp = new Socket(AddressFamily.InterNetwork, SocketType.Stream, ProtocolType.Tcp) { NoDelay = true };
                try
                {
                    tcp.Bind(new IPEndPoint(local, 0));
                    await tcp.ConnectAsync(new IPEndPoint(IPAddress.Parse(context.DnsEndPoint.Host), context.DnsEndPoint.Port), cancellationToken);
                    return new NetworkStream(tcp, ownsSocket: true);
                }
                catch
                {
                    tcp.Dispose();
                    throw;
                }
            },
        };
        var client = new RawClient(new HttpMessageInvoker(handler));
        try
        {
            using var cts = new CancellationTokenSource(Wait.Default);
            await client.socket.ConnectAsync(uri, client.invoker, cts.Token);
            return client;
        }
        catch
        {
            await client.DisposeAsync();
            throw;
        }
    }

    public Task SendAsync(object envelope) => SendTextAsync(JsonSerializer.Serialize(envelope));

    public Task SendTextAsync(string text) => SendBytesAsync(Encoding.UTF8.GetBytes(text), WebSocketMessageType.Text);

    public async Task SendBytesAsync(byte[] bytes, WebSocketMessageType type)
    {
        using var cts = new CancellationTokenSource(Wait.Default);
        await socket.SendAsync(bytes, type, endOfMessage: true, cts.Token);
    }

    /// <summary>Sends one text message made of <paramref name="chunk"/> <paramref name="times"/> times over, chunk by chunk, so a huge message costs the sender one chunk.</summary>
    public async Task SendRepeatedAsync(byte[] chunk, int times)
    {
        using var cts = new CancellationTokenSource(Wait.Default);
        for (int i = 0; i < times; i++)
        {
            await socket.SendAsync(chunk, WebSocketMessageType.Text, endOfMessage: i == times - 1, cts.Token);
        }
    }

    /// <summary>The next message from the bridge, parsed.</summary>
    public async Task<JsonElement> ReceiveAsync(TimeSpan? timeout = null)
    {
        using var cts = new CancellationTokenSource(timeout ?? Wait.Default);
        (JsonElement? message, _, _) = await NextFrameAsync(cts.Token, "The bridge sent nothing in time.");
        return message ?? throw new InvalidOperationException("The bridge closed the connection.");
    }

    /// <summary>The next frame as it came, text or binary, unparsed (compressed subscriptions send binary CBOR).</summary>
    public async Task<(WebSocketMessageType Type, byte[] Bytes)> ReceiveFrameAsync(TimeSpan? timeout = null)
    {
        using var cts = new CancellationTokenSource(timeout ?? Wait.Default);
        using var message = new MemoryStream();
        var buffer = new byte[16 * 1024];
        while (true)
        {
            WebSocketReceiveResult result = await socket.ReceiveAsync(buffer, cts.Token);
            if (result.MessageType == WebSocketMessageType.Close)
            {
                throw new InvalidOperationException("The bridge closed the connection.");
            }

            message.Write(buffer, 0, result.Count);
            if (result.EndOfMessage)
            {
                return (result.MessageType, message.ToArray());
            }
        }
    }

    /// <summary>The next message, which must be of <paramref name="op"/>.</summary>
    public async Task<JsonElement> ExpectAsync(string op, TimeSpan? timeout = null)
    {
        JsonElement message = await ReceiveAsync(timeout);
        string? actual = message.TryGetProperty("op", out JsonElement value) ? value.GetString() : null;
        if (actual != op)
        {
            throw new Xunit.Sdk.XunitException($"Expected '{op}' from the bridge, got {message.GetRawText()}");
        }

        return message;
    }

    /// <summary>
    /// Sends a call to a service nobody offers and returns every message that came before its
    /// answer: the bridge handles one connection in order, so this proves the connection still
    /// works and shows all it sent in reply to what came before.
    /// </summary>
    public async Task<List<JsonElement>> CaughtUpAsync()
    {
        string id = $"probe:{Interlocked.Increment(ref probes)}";
        await SendAsync(new { op = "call_service", id, service = Names.Unique("/nobody_offers") });
        var before = new List<JsonElement>();
        while (true)
        {
            JsonElement message = await ReceiveAsync();
            if (message.Str("op") == "service_response" && message.Str("id") == id)
            {
                Xunit.Assert.False(message.GetProperty("result").GetBoolean());
                return before;
            }

            before.Add(message);
        }
    }

    /// <summary>
    /// Reads until the bridge closes the connection, skipping what comes before, and returns the
    /// close frame's status and reason and every message that came first.
    /// </summary>
    public async Task<(WebSocketCloseStatus? Status, string? Reason, List<JsonElement> Before)> ClosedAsync(TimeSpan? timeout = null)
    {
        var before = new List<JsonElement>();
        using var cts = new CancellationTokenSource(timeout ?? Wait.Default);
        while (true)
        {
            (JsonElement? message, WebSocketCloseStatus? status, string? reason) = await NextFrameAsync(cts.Token, "The bridge did not close the connection in time.");
            if (message is null)
            {
                return (status, reason, before);
            }

            before.Add(message.Value);
        }
    }

    /// <summary>The next whole message, or <c>null</c> with the close frame's status and reason.</summary>
    private async Task<(JsonElement? Message, WebSocketCloseStatus? Status, string? Reason)> NextFrameAsync(CancellationToken cancellationToken, string timedOut)
    {
        using var message = new MemoryStream();
        var buffer = new byte[16 * 1024];
        try
        {
            while (true)
            {
                WebSocketReceiveResult result = await socket.ReceiveAsync(buffer, cancellationToken);
                if (result.MessageType == WebSocketMessageType.Close)
                {
                    return (null, result.CloseStatus, result.CloseStatusDescription);
                }

                message.Write(buffer, 0, result.Count);
                if (result.EndOfMessage)
                {
                    using JsonDocument document = JsonDocument.Parse(message.ToArray());
                    return (document.RootElement.Clone(), null, null);
                }
            }
        }
        catch (OperationCanceledException)
        {
            throw new TimeoutException(timedOut);
        }
    }

    public async ValueTask DisposeAsync()
    {
        try
        {
            using var cts = new CancellationTokenSource(TimeSpan.FromSeconds(2));
            if (socket.State == WebSocketState.Open)
            {
                await socket.CloseAsync(WebSocketCloseStatus.NormalClosure, "done", cts.Token);
            }
        }
        catch (Exception e) when (e is WebSocketException or OperationCanceledException)
        {
            // The test is over; the bridge side copes with an abrupt end.
        }

        socket.Dispose();
        invoker?.Dispose();
    }
}

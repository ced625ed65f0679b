namespace RosSharp.Tests.Support;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Net;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.AspNetCore.Builder;
using Microsoft.AspNetCore.Hosting;
using Microsoft.AspNetCore.Hosting.Server;
using Microsoft.AspNetCore.Hosting.Server.Features;
using Microsoft.AspNetCore.Http;
using Microsoft.Extensions.DependencyInjection;
using Microsoft.Extensions.Hosting;
using Microsoft.Extensions.Logging;

/// <summary>
/// A scriptable stand-in for a rosbridge server on a real Kestrel WebSocket endpoint at an
/// OS-assigned port: it records every text message it receives, in order, and sends whatever
/// text a test tells it to. It understands no operation itself; <see cref="OnText"/> scripts
/// replies where a test needs them.
/// </summary>
/// <remarks>
/// It is a scripted server for the client's side of the wire, for what the real bridge
/// (<c>RosBridgeServer</c>) never shows a client on cue: silence, malformed or oversized frames,
/// replies in a chosen order or split, a stalled reader, a dropped connection mid-operation, and
/// the exact frames the client sent. It does not relay: a test that needs a publish to reach a
/// subscriber, or a call to reach a service, runs the real bridge (<c>EndToEnd/BridgeSession</c>,
/// <c>Support/Ros1/RelayFixture</c>).
/// </remarks>
public sealed class LoopbackBridge : IAsyncDisposable
{
    private static readonly JsonSerializerOptions Relaxed = new() { Encoder = System.Text.Encodings.Web.JavaScriptEncoder.UnsafeRelaxedJsonEscaping };
    private readonly WebApplication app;
    private readonly object gate = new();
    private readonly List<string> received = new();
    private readonly List<JsonElement> parsed = new();
    private readonly Dictionary<string, int> opCounts = new(StringComparer.Ordinal);
    private readonly List<LoopbackConnection> connections = new();
    private readonly List<string> errors = new();
    private int binaryMessages;

    private LoopbackBridge(WebApplication app)
    {
        this.app = app;
    }

    /// <summary>The address to connect to, <c>ws://127.0.0.1:port/</c>.</summary>
    public Uri Uri { get; private set; } = null!;

    /// <summary>
    /// Called for each text message, after it is recorded, on the receiving connection's read
    /// loop: the next message of that connection waits until the returned task completes.
    /// </summary>
    public Func<LoopbackConnection, string, Task>? OnText { get; set; }

    /// <summary>Every text message received so far, from every connection, in arrival order.</summary>
    public IReadOnlyList<string> Received
    {
        get
        {
            lock (gate)
            {
                return received.ToArray();
            }
        }
    }

    /// <summary>How many text messages have arrived.</summary>
    public int ReceivedCount
    {
        get
        {
            lock (gate)
            {
                return received.Count;
            }
        }
    }

    /// <summary>How many binary messages arrived; rosbridge expects text, so this should stay 0.</summary>
    public int BinaryMessages => Volatile.Read(ref binaryMessages);

    /// <summary>What went wrong on the server side: invalid UTF-8, a script that threw.</summary>
    public IReadOnlyList<string> Errors
    {
        get
        {
            lock (gate)
            {
                return errors.ToArray();
            }
        }
    }

    /// <summary>The connections accepted so far, open or not.</summary>
    public IReadOnlyList<LoopbackConnection> Connections
    {
        get
        {
            lock (gate)
            {
                return connections.ToArray();
            }
        }
    }

    /// <summary>JSON text of <paramref name="value"/> (an anonymous object will do), non-ASCII characters unescaped, as a bridge would send it.</summary>
    public static string ToJson(object value) => JsonSerializer.Serialize(value, Relaxed);

    /// <summary>Starts a bridge on 127.0.0.1 at <paramref name="port"/>, or at a port the OS picks; a stopped bridge's port restarts it.</summary>
    public static async Task<LoopbackBridge> StartAsync(int port = 0)
    {
        WebApplicationBuilder builder = WebApplication.CreateSlimBuilder();
        builder.Logging.ClearProviders();
        builder.WebHost.UseKestrel(kestrel => kestrel.Listen(IPAddress.Loopback, port));
        builder.Services.Configure<HostOptions>(host => host.ShutdownTimeout = TimeSpan.FromSeconds(2));
        WebApplication app = builder.Build();
        var bridge = new LoopbackBridge(app);
        app.UseWebSockets(new WebSocketOptions { KeepAliveInterval = TimeSpan.Zero });
        app.Run(bridge.AcceptAsync);
        await app.StartAsync().ConfigureAwait(false);
        string address = app.Services.GetRequiredService<IServer>().Features.Get<IServerAddressesFeature>()!.Addresses.Single();
        bridge.Uri = new Uri(address.Replace("http://", "ws://", StringComparison.Ordinal).TrimEnd('/') + "/");
        return bridge;
    }

    /// <summary>The received messages whose <c>op</c> is <paramref name="op"/>, parsed, in arrival order.</summary>
    public IReadOnlyList<JsonElement> ReceivedOps(string op)
    {
        lock (gate)
        {
            return parsed.Where(m => OpOf(m) == op).ToArray();
        }
    }

    /// <summary>Every received message, parsed, in arrival order.</summary>
    public IReadOnlyList<JsonElement> ReceivedMessages()
    {
        lock (gate)
        {
            return parsed.ToArray();
        }
    }

    /// <summary>How many messages with <paramref name="op"/> have arrived; cheap enough to poll.</summary>
    public int CountOf(string op)
    {
        lock (gate)
        {
            return opCounts.TryGetValue(op, out int count) ? count : 0;
        }
    }

    /// <summary>Waits for a received message with <paramref name="op"/> that <paramref name="match"/> accepts, and returns it parsed.</summary>
    public async Task<JsonElement> WaitForOpAsync(string op, Func<JsonElement, bool>? match = null, TimeSpan? timeout = null)
    {
        JsonElement found = default;
        await Poll.UntilAsync(
            () =>
            {
                JsonElement[] candidates = ReceivedOps(op).Where(m => match?.Invoke(m) ?? true).ToArray();
                if (candidates.Length == 0)
                {
                    return false;
                }

                found = candidates[0];
                return true;
            },
            $"the bridge to receive a '{op}' message",
            timeout).ConfigureAwait(false);
        return found;
    }

    /// <summary>Waits for the first connection and returns it.</summary>
    public async Task<LoopbackConnection> WaitForConnectionAsync(TimeSpan? timeout = null)
    {
        await Poll.UntilAsync(() => Connections.Count > 0, "a client to connect to the bridge", timeout).ConfigureAwait(false);
        return Connections[0];
    }

    /// <summary>Sends <paramref name="text"/> to the latest connection; completes when it is written.</summary>
    public async Task SendAsync(string text)
    {
        await WaitForConnectionAsync().ConfigureAwait(false);
        await Connections[^1].SendAsync(text).ConfigureAwait(false);
    }

    /// <summary>Cuts every connection without a close handshake, as a crashed server would.</summary>
    public void AbortConnections()
    {
        foreach (LoopbackConnection connection in Connections)
        {
            connection.Abort();
        }
    }

    /// <summary>Closes every connection with a close handshake, as a server shutting down politely would.</summary>
    public Task CloseConnectionsAsync() => Task.WhenAll(Connections.Select(c => c.CloseAsync()));

    /// <summary>Cuts every connection and stops the server.</summary>
    public async ValueTask DisposeAsync()
    {
        AbortConnections();
        await app.StopAsync().ConfigureAwait(false);
        await app.DisposeAsync().ConfigureAwait(false);
    }

    internal void Record(string text)
    {
        JsonElement message;
        try
        {
            using var document = JsonDocument.Parse(text);
            message = document.RootElement.Clone();
        }
        catch (JsonException e)
        {
            RecordError($"A message that is not JSON arrived ({e.Message}): {text}");
            return;
        }

        string op = OpOf(message) ?? "";
        lock (gate)
        {
            received.Add(text);
            parsed.Add(message);
            opCounts[op] = (opCounts.TryGetValue(op, out int count) ? count : 0) + 1;
        }
    }

    internal void RecordBinary() => Interlocked.Increment(ref binaryMessages);

    internal void RecordError(string error)
    {
        lock (gate)
        {
            errors.Add(error);
        }
    }

    private static string? OpOf(JsonElement message) =>
        message.ValueKind == JsonValueKind.Object && message.TryGetProperty("op", out JsonElement op) && op.ValueKind == JsonValueKind.String ? op.GetString() : null;

    private async Task AcceptAsync(HttpContext context)
    {
        if (!context.WebSockets.IsWebSocketRequest)
        {
            context.Response.StatusCode = StatusCodes.Status400BadRequest;
            return;
        }

        using System.Net.WebSockets.WebSocket socket = await context.WebSockets.AcceptWebSocketAsync().ConfigureAwait(false);
        var connection = new LoopbackConnection(this, socket);
        lock (gate)
        {
            connections.Add(connection);
        }

        await connection.RunAsync(context.RequestAborted).ConfigureAwait(false);
    }
}

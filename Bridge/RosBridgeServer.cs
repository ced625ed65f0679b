namespace RosSharp.Bridge;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Net;
using System.Net.WebSockets;
using System.Security.Cryptography.X509Certificates;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.AspNetCore.Builder;
using Microsoft.AspNetCore.Hosting;
using Microsoft.AspNetCore.Hosting.Server;
using Microsoft.AspNetCore.Hosting.Server.Features;
using Microsoft.AspNetCore.Http;
using Microsoft.AspNetCore.Http.Features;
using Microsoft.Extensions.DependencyInjection;
using Microsoft.Extensions.Hosting;
using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Abstractions;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// A rosbridge v2 protocol server on Kestrel that relays topics, services and ROS 2 actions
/// between its own WebSocket clients, so RosSharp programs can talk to each other without ROS.
/// </summary>
/// <remarks>
/// It follows the Python rosbridge server where clients can tell, and does better where that
/// server falls short: cancels are relayed while goals run, a departing client's goals are
/// cancelled at their advertiser, a departing advertiser's goals and a departing provider's calls
/// end at once with a reason, and ids are scoped per connection (see <see cref="ActionRouter"/>,
/// <see cref="ServiceRouter"/>). Each client is served by its own read loop and writer loop, so a
/// slow client delays only itself and, for at most <see cref="RosBridgeServerOptions.SendQueueWait"/>,
/// those sending to it.
/// </remarks>
/// <example>
/// <code>
/// await using var bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 }, ct);
/// var socket = new RosSocket(new WebSocketNetProtocol(bridge.Uri));
/// </code>
/// </example>
public sealed class RosBridgeServer : IAsyncDisposable
{
    private static readonly TimeSpan StopTimeout = TimeSpan.FromSeconds(5);

    private readonly WebApplication app;
    private readonly OperationDispatcher dispatcher;
    private readonly ISerializer serializer;
    private readonly RosBridgeServerOptions options;
    private readonly ILogger logger;
    private readonly X509Certificate2? ownedCertificate;
    private readonly CancellationTokenSource stopping = new();
    private readonly ConcurrentDictionary<long, (BridgeConnection Client, Task Run)> running = new();
    private readonly ConnectionSlots slots;
    private readonly RepeatLimiter refusals;
    private long nextClient;
    private int disposed;

    private RosBridgeServer(WebApplication app, RosBridgeServerOptions options, ILogger logger, X509Certificate2? ownedCertificate, ConnectionSlots slots, RepeatLimiter refusals)
    {
        this.ownedCertificate = ownedCertificate;
        this.app = app;
        this.options = options;
        this.logger = logger;
        serializer = MicrosoftSerializer.Instance;
        this.slots = slots;
        this.refusals = refusals;
        AuthenticationCheck? authentication = options.AuthenticationSecret is { } secret
            ? new AuthenticationCheck(secret, options.AuthenticationClockSkew)
            : null;
        var topics = new TopicRouter(Types.TypeRegistry.Standard);
        var actions = new ActionRouter(Types.TypeRegistry.Standard);
        dispatcher = new OperationDispatcher(
            serializer,
            topics,
            new ServiceRouter(Types.TypeRegistry.Standard),
            actions,
            options.Rosapi ? new Rosapi.ActionServersService(actions, topics) : null,
            authentication,
            logger);
    }

    /// <summary>The address clients connect to, with the port the operating system chose when <see cref="RosBridgeServerOptions.Port"/> was 0.</summary>
    public Uri Uri { get; private set; } = null!;

    /// <summary>How many clients are connected now.</summary>
    public int ConnectionCount => running.Count;

    /// <summary>How many accepted TCP connections from <paramref name="address"/> are open now, WebSockets or not (for tests).</summary>
    internal int AcceptedConnectionsFrom(IPAddress address) => slots.AcceptedFrom(ConnectionSlots.AddressKey(address));

    /// <summary>A snapshot of every connected client (send queue, dropped messages, authentication), in connection order.</summary>
    public IReadOnlyList<RosBridgeConnectionStatistics> GetConnectionStatistics() => running.Values
        .Select(entry => entry.Client)
        .OrderBy(client => client.Number)
        .Select(client => new RosBridgeConnectionStatistics(client.Number, client.Remote, client.QueuedMessages, client.DroppedMessages, client.IsAuthenticated, client.FragmentedMessages, client.QueuedBytes, client.SentMessages))
        .ToList();

    /// <summary>Starts a bridge and returns once it accepts connections.</summary>
    /// <exception cref="ArgumentException">The options are invalid (host, port, sizes, limits or secret).</exception>
    /// <exception cref="System.IO.IOException">The address is in use or cannot be bound.</exception>
    /// <exception cref="System.Security.Cryptography.CryptographicException">The certificate file cannot be read (wrong password, not PKCS#12).</exception>
    public static async Task<RosBridgeServer> StartAsync(RosBridgeServerOptions options, CancellationToken cancellationToken = default)
    {
        ArgumentNullException.ThrowIfNull(options);
        IPAddress address = ParseHost(options.Host);
        if (options.Port is < 0 or > 65535)
        {
            throw new ArgumentException($"The port is {options.Port}; it must be 0 to 65535.", nameof(options));
        }

        if (options.MaxMessageSize < 1)
        {
            throw new ArgumentException("MaxMessageSize must be at least 1 byte.", nameof(options));
        }

        if (options.FragmentSize is < 1)
        {
            throw new ArgumentException("FragmentSize must be at least 1 character, or null.", nameof(options));
        }

        if (options.MaxClients < 1 || options.MaxSendQueueBytes < 1)
        {
            throw new ArgumentException("MaxClients and MaxSendQueueBytes must each be at least 1.", nameof(options));
        }

        if (options.MaxPendingAuthentications < 1 || options.MaxConnectionsPerAddress < 1 || options.MaxHttpConnections < 1)
        {
            throw new ArgumentException("MaxPendingAuthentications, MaxConnectionsPerAddress and MaxHttpConnections must each be at least 1.", nameof(options));
        }

        RequirePositive(options.AuthenticationTimeout, nameof(options.AuthenticationTimeout));
        if (options.SendQueueWait < TimeSpan.Zero || options.SendQueueWait.TotalMilliseconds > int.MaxValue)
        {
            throw new ArgumentException($"SendQueueWait is {options.SendQueueWait}; it must be zero (never wait) or positive and at most {TimeSpan.FromMilliseconds(int.MaxValue)}.", nameof(options));
        }
        RequirePositive(options.RequestHeadersTimeout, nameof(options.RequestHeadersTimeout));
        RequirePositive(options.KeepAliveTimeout, nameof(options.KeepAliveTimeout));
        if (options.IdleTimeout is { } idle)
        {
            RequirePositive(idle, nameof(options.IdleTimeout));
        }

        if (options.AuthenticationSecret is { Length: 0 })
        {
            throw new ArgumentException("AuthenticationSecret is empty; leave it unset to run without authentication.", nameof(options));
        }

        X509Certificate2? certificate = LoadCertificate(options);

        ILogger logger = options.Logger ?? options.LoggerFactory?.CreateLogger("RosSharp.Bridge") ?? NullLogger.Instance;

        // Made before Kestrel is configured: its connection middleware counts into them.
        var slots = new ConnectionSlots(options.MaxClients, options.MaxPendingAuthentications, options.MaxConnectionsPerAddress);
        var refusals = new RepeatLimiter(options.RepeatedWarningInterval);
        var accepted = new AcceptedConnectionLimit(slots, refusals, logger);
        WebApplicationBuilder builder = WebApplication.CreateEmptyBuilder(new WebApplicationOptions());
        builder.WebHost.UseKestrelCore().ConfigureKestrel(kestrel =>
        {
            kestrel.AddServerHeader = false;

            // Kestrel's defaults keep a half-sent request 30 s and a silent connection 130 s, and
            // count no connections at all; each held socket costs the bridge little, but a flood
            // of them costs descriptors and, unbounded, every later client its place.
            kestrel.Limits.RequestHeadersTimeout = options.RequestHeadersTimeout;
            kestrel.Limits.KeepAliveTimeout = options.KeepAliveTimeout;
            kestrel.Limits.MaxConcurrentConnections = options.MaxHttpConnections;
            kestrel.Limits.MaxConcurrentUpgradedConnections = options.MaxUpgradedConnections;
            kestrel.Listen(address, options.Port, listen =>
            {
                // First, before TLS and HTTP: a connection past its address's limit costs nothing but its accept.
                listen.Use(accepted.Wrap);
                if (certificate is not null)
                {
                    listen.UseHttps(certificate);
                }
            });
        });
        builder.Services.AddSingleton<IHostLifetime, EmbeddedHostLifetime>();
        builder.Services.AddSingleton(options.LoggerFactory ?? NullLoggerFactory.Instance);
        WebApplication app = builder.Build();
        var server = new RosBridgeServer(app, options, logger, ReferenceEquals(certificate, options.Certificate) ? null : certificate, slots, refusals);
        app.UseWebSockets(new WebSocketOptions { KeepAliveInterval = TimeSpan.FromSeconds(30) });
        app.Run(server.AcceptAsync);
        try
        {
            await app.StartAsync(cancellationToken).ConfigureAwait(false);
        }
        catch
        {
            await app.DisposeAsync().ConfigureAwait(false);
            server.ownedCertificate?.Dispose();
            throw;
        }

        string bound = app.Services.GetRequiredService<IServer>().Features.GetRequiredFeature<IServerAddressesFeature>().Addresses.First();
        int port = new Uri(bound).Port;
        server.Uri = new UriBuilder(certificate is null ? "ws" : "wss", address.ToString(), port).Uri;
        logger.LogInformation("rosbridge listening on {Uri}.", server.Uri);
        return server;
    }

    /// <summary>Closes every connection (flushing what is queued for it) and stops listening. Safe to call more than once.</summary>
    public async ValueTask DisposeAsync()
    {
        if (Interlocked.Exchange(ref disposed, 1) != 0)
        {
            return;
        }

        await stopping.CancelAsync().ConfigureAwait(false);
        await Task.WhenAll(running.Values.Select(entry => entry.Run)).ConfigureAwait(false);
        using (var timeout = new CancellationTokenSource(StopTimeout))
        {
            await app.StopAsync(timeout.Token).ConfigureAwait(false);
        }

        await app.DisposeAsync().ConfigureAwait(false);
        stopping.Dispose();
        ownedCertificate?.Dispose();
        foreach (string summary in refusals.Flush())
        {
            logger.LogWarning("Refused connections: {Summary}", summary);
        }

        logger.LogInformation("rosbridge on {Uri} stopped.", Uri);
    }

    private static X509Certificate2? LoadCertificate(RosBridgeServerOptions options)
    {
        if (options.Certificate is not null)
        {
            return options.Certificate;
        }

        return options.CertificatePath is { } path
            ? X509CertificateLoader.LoadPkcs12FromFile(path, options.CertificatePassword)
            : null;
    }

    private static void RequirePositive(TimeSpan value, string name)
    {
        // Timers take at most int.MaxValue milliseconds (about 24.8 days).
        if (value <= TimeSpan.Zero || value.TotalMilliseconds > int.MaxValue)
        {
            throw new ArgumentException($"{name} is {value}; it must be positive and at most {TimeSpan.FromMilliseconds(int.MaxValue)}.", "options");
        }
    }

    private static IPAddress ParseHost(string host)
    {
        if (string.Equals(host, "localhost", StringComparison.OrdinalIgnoreCase))
        {
            return IPAddress.Loopback;
        }

        return IPAddress.TryParse(host, out IPAddress? address)
            ? address
            : throw new ArgumentException($"The host '{host}' is neither an IP address nor 'localhost'.", nameof(host));
    }

    private async Task AcceptAsync(HttpContext context)
    {
        if (!context.WebSockets.IsWebSocketRequest)
        {
            context.Response.StatusCode = StatusCodes.Status400BadRequest;
            await context.Response.WriteAsync("This is a rosbridge v2 WebSocket endpoint; connect with a WebSocket client.\n", context.RequestAborted).ConfigureAwait(false);
            return;
        }

        if (stopping.IsCancellationRequested)
        {
            context.Response.StatusCode = StatusCodes.Status503ServiceUnavailable;
            return;
        }

        string address = ConnectionSlots.AddressKey(context.Connection.RemoteIpAddress);
        string remote = $"{context.Connection.RemoteIpAddress}:{context.Connection.RemotePort}";

        // Refused before the upgrade: a plain HTTP answer costs less than a WebSocket and its close.
        if (!slots.TryEnterAddress(address))
        {
            WarnRefused("Refused a connection from an address at its limit", "Refused a connection from {Remote}: {Address} already has its maximum of {MaxPerAddress} connections open.", remote, address, slots.MaxPerAddress);
            context.Response.StatusCode = StatusCodes.Status429TooManyRequests;
            await context.Response.WriteAsync($"{address} already has {slots.MaxPerAddress} connections to this bridge open.\n", context.RequestAborted).ConfigureAwait(false);
            return;
        }

        try
        {
            WebSocket socket;
            try
            {
                socket = await context.WebSockets.AcceptWebSocketAsync().ConfigureAwait(false);
            }
            catch (InvalidOperationException) when (!context.Response.HasStarted)
            {
                // Kestrel's own cap on upgraded connections, above the bridge's slots: reached
                // only while more refusals than it leaves room for are being closed.
                WarnRefused("Refused a connection at Kestrel's limit", "Refused a connection from {Remote}: Kestrel already holds its maximum of {MaxUpgraded} WebSocket connections.", remote, options.MaxUpgradedConnections);
                context.Response.StatusCode = StatusCodes.Status503ServiceUnavailable;
                return;
            }

            await ServeAsync(socket, remote).ConfigureAwait(false);
        }
        finally
        {
            slots.LeaveAddress(address);
        }
    }

    private async Task ServeAsync(WebSocket socket, string remote)
    {
        // With a secret, a connection waits to authenticate on a slot of its own, so sockets that
        // never authenticate cannot hold the places of clients that can.
        bool pending = options.AuthenticationSecret is not null;
        if (!slots.TryTake(pending))
        {
            if (pending)
            {
                WarnRefused("Refused a connection while the authentication queue was full", "Refused a connection from {Remote}: {MaxPending} connections already wait to authenticate.", remote, slots.MaxPending);
                await RefuseAsync(socket, $"too many connections waiting to authenticate: at most {slots.MaxPending}").ConfigureAwait(false);
            }
            else
            {
                WarnRefused("Refused a connection while the bridge was full", "Refused a connection from {Remote}: the bridge already serves its maximum of {MaxClients} clients.", remote, slots.MaxClients);
                await RefuseAsync(socket, ConnectionSlots.FullReason(slots.MaxClients)).ConfigureAwait(false);
            }

            return;
        }

        long number = Interlocked.Increment(ref nextClient);
        var client = new BridgeConnection(number, remote, socket, dispatcher, serializer, options, slots, logger);
        try
        {
            logger.LogInformation("Client {Number} ({Remote}) connected.", number, remote);
            Task run = client.RunAsync(stopping.Token);
            running[number] = (client, run);
            try
            {
                await run.ConfigureAwait(false);
            }
            finally
            {
                running.TryRemove(number, out _);
            }
        }
        finally
        {
            slots.Release(client.HoldsPendingSlot);
        }
    }

    // A flood of refused connections gets one line per kind and interval (naming the first address), then a count of those held back.
    private void WarnRefused(string kind, string message, params object?[] args)
    {
        if (!refusals.Admit(kind, out string? summary))
        {
            return;
        }

        if (summary is not null)
        {
            logger.LogWarning("Refused connections: {Summary}", summary);
        }

#pragma warning disable CA2254 // The templates are the constant ones above.
        logger.LogWarning(message, args);
#pragma warning restore CA2254
    }

    private static async Task RefuseAsync(WebSocket socket, string reason)
    {
        using var timeout = new CancellationTokenSource(TimeSpan.FromSeconds(1));
        try
        {
            await socket.CloseOutputAsync(ConnectionSlots.TryAgainLater, reason, timeout.Token).ConfigureAwait(false);
        }
        catch (Exception e) when (e is WebSocketException or OperationCanceledException)
        {
            // The client left first; there is nobody to tell.
        }
    }
}

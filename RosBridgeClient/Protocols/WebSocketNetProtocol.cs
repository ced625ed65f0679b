namespace RosSharp.RosBridgeClient.Protocols;

using System;
using System.Buffers;
#if NET7_0_OR_GREATER
using System.Net.Http;
using System.Net.Sockets;
#endif
using System.Net.Security;
using System.Net.WebSockets;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Internal;

/// <summary>The default transport, on <see cref="ClientWebSocket"/> (<c>ws://</c> and <c>wss://</c>).</summary>
/// <remarks>
/// On a <see cref="RosSocket"/> it bounds every message while reading it: one longer than
/// <see cref="RosSocketOptions.MaxMessageSize"/> bytes is read to its end and thrown away as it
/// arrives, never assembled, with a warning that names its size; the connection goes on.
/// </remarks>
public sealed class WebSocketNetProtocol : IProtocol, IBoundedReceiver, IServerCloseReport, IBatchingSender, INonRetainingSender
{
    private const int ReceiveChunk = 64 * 1024;
    private ClientWebSocket socket = new();
#if NET7_0_OR_GREATER
    private HttpMessageInvoker? invoker;
    private CoalescingStream? connection;
#endif

    // One reader at a time (IProtocol's contract), so one buffer serves every receive.
    private readonly byte[] buffer = new byte[ReceiveChunk];
    private long maxBytes = long.MaxValue;
    private Action<string>? skipped;
    private volatile int lastCloseStatus; // 0 until the connection ends
    private volatile string? lastCloseReason;

    /// <summary>A transport to <paramref name="uri"/>, for example <c>ws://localhost:9090</c>.</summary>
    public WebSocketNetProtocol(string uri)
        : this(new Uri(uri ?? throw new ArgumentNullException(nameof(uri))))
    {
    }

    /// <summary>A transport to <paramref name="uri"/>.</summary>
    public WebSocketNetProtocol(Uri uri)
    {
        Uri = uri ?? throw new ArgumentNullException(nameof(uri));
        if (uri.Scheme != "ws" && uri.Scheme != "wss")
        {
            throw new ArgumentException($"A rosbridge address starts with ws:// or wss://, not {uri.Scheme}://.", nameof(uri));
        }
    }

    /// <inheritdoc />
    public Uri Uri { get; }

    /// <summary>
    /// Accepts or refuses the server's TLS certificate for <c>wss://</c>. Unset, the system's
    /// validation applies; set it only to trust a test certificate.
    /// </summary>
    public RemoteCertificateValidationCallback? RemoteCertificateValidationCallback { get; set; }

    /// <inheritdoc />
    public bool IsAlive => socket.State == WebSocketState.Open;

    /// <inheritdoc />
    int? IServerCloseReport.LastCloseStatus => lastCloseStatus is 0 ? null : lastCloseStatus;

    /// <inheritdoc />
    string? IServerCloseReport.LastCloseReason => lastCloseReason;

    /// <inheritdoc />
    /// <remarks>Called again after a connection has ended, it opens a new one, so a <see cref="RosSocket"/> can reconnect.</remarks>
    public async Task ConnectAsync(CancellationToken cancellationToken)
    {
        if (socket.State != WebSocketState.None)
        {
            // A ClientWebSocket connects once; a reconnect needs a fresh one.
            socket.Dispose();
            socket = new ClientWebSocket();
        }

        lastCloseStatus = 0;
        lastCloseReason = null;

        try
        {
#if NET7_0_OR_GREATER
            invoker?.Dispose();
            invoker = new HttpMessageInvoker(NewHandler());
            await socket.ConnectAsync(Uri, invoker, cancellationToken).ConfigureAwait(false);
#else
            if (RemoteCertificateValidationCallback is not null)
            {
                socket.Options.RemoteCertificateValidationCallback = RemoteCertificateValidationCallback;
            }

            await socket.ConnectAsync(Uri, cancellationToken).ConfigureAwait(false);
#endif
        }
        catch (WebSocketException e)
        {
            throw new RosConnectionException(Uri, RosConnectionException.Describe(e), e);
        }
    }

    /// <inheritdoc />
    public Task SendAsync(ReadOnlyMemory<byte> utf8Text, CancellationToken cancellationToken) =>
        SendAsync(utf8Text, more: false, cancellationToken);

    /// <inheritdoc />
    Task IBatchingSender.SendAsync(ReadOnlyMemory<byte> utf8Text, bool more, CancellationToken cancellationToken) =>
        SendAsync(utf8Text, more, cancellationToken);

    /// <inheritdoc />
    Task IBatchingSender.FlushAsync(CancellationToken cancellationToken)
    {
#if NET7_0_OR_GREATER
        return connection is { } held ? FlushAsync(held, cancellationToken) : Task.CompletedTask;
#else
        return Task.CompletedTask;
#endif
    }

#if NET7_0_OR_GREATER
    private async Task FlushAsync(CoalescingStream held, CancellationToken cancellationToken)
    {
        try
        {
            await held.FlushPendingAsync(cancellationToken).ConfigureAwait(false);
        }
        catch (System.IO.IOException e)
        {
            throw BrokeWhileSending(e);
        }
    }

    /// <summary>How many writes the current connection made to its socket (tests see the batching in it).</summary>
    internal int ConnectionWrites => connection?.InnerWrites ?? 0;

    /// <summary>
    /// The HTTP handler of one connection: it hands <see cref="ClientWebSocket"/> the TCP stream
    /// wrapped in a <see cref="CoalescingStream"/>, below TLS, and takes the certificate check.
    /// </summary>
    private SocketsHttpHandler NewHandler()
    {
        var handler = new SocketsHttpHandler
        {
            UseCookies = false,
            AllowAutoRedirect = false,
            PooledConnectionLifetime = TimeSpan.Zero,
            ConnectCallback = async (context, token) =>
            {
                var tcp = new Socket(SocketType.Stream, ProtocolType.Tcp) { NoDelay = true };
                try
                {
                    await tcp.ConnectAsync(context.DnsEndPoint, token).ConfigureAwait(false);
                }
                catch
                {
                    tcp.Dispose();
                    throw;
                }

                var stream = new CoalescingStream(new NetworkStream(tcp, ownsSocket: true));
                connection = stream;
                return stream;
            },
        };
        if (RemoteCertificateValidationCallback is not null)
        {
            handler.SslOptions.RemoteCertificateValidationCallback = RemoteCertificateValidationCallback;
        }

        return handler;
    }
#endif

    private async Task SendAsync(ReadOnlyMemory<byte> utf8Text, bool more, CancellationToken cancellationToken)
    {
#if NET7_0_OR_GREATER
        // Only small messages wait for company; a large one is its own batch.
        if (connection is { } stream)
        {
            stream.Holding = more && utf8Text.Length < CoalescingStream.Capacity / 2;
        }
#endif
        try
        {
#if NET5_0_OR_GREATER
            await socket.SendAsync(utf8Text, WebSocketMessageType.Text, endOfMessage: true, cancellationToken).ConfigureAwait(false);
#else
            var segment = System.Runtime.InteropServices.MemoryMarshal.TryGetArray(utf8Text, out ArraySegment<byte> array)
                ? array
                : new ArraySegment<byte>(utf8Text.ToArray());
            await socket.SendAsync(segment, WebSocketMessageType.Text, endOfMessage: true, cancellationToken).ConfigureAwait(false);
#endif
        }
        catch (WebSocketException e)
        {
            throw BrokeWhileSending(e);
        }
#if NET7_0_OR_GREATER
        finally
        {
            if (connection is { } written)
            {
                written.Holding = false;
            }
        }
#endif
    }

    private RosConnectionException BrokeWhileSending(Exception e) => new(Uri, "the connection broke while sending: " + e.Message, e);

    /// <inheritdoc />
    void IBoundedReceiver.Limit(long maxBytes, Action<string> skipped)
    {
        this.maxBytes = maxBytes;
        this.skipped = skipped;
    }

    /// <inheritdoc />
    /// <remarks>
    /// A message that fits one read is copied once, out of the receive buffer. A longer one is read
    /// straight into an array rented from the pool, grown by doubling, and copied once into the
    /// array handed over: no stream whose every growth is another copy and, past 85 KB, another
    /// large-object array left behind.
    /// </remarks>
    public async Task<byte[]?> ReceiveAsync(CancellationToken cancellationToken)
    {
        byte[]? assembly = null;
        int assembled = 0;
        long length = 0;
        try
        {
            while (true)
            {
                Memory<byte> target = assembly is null ? buffer : Room(ref assembly, assembled);
                ValueWebSocketReceiveResult result = await socket.ReceiveAsync(target, cancellationToken).ConfigureAwait(false);
                if (result.MessageType == WebSocketMessageType.Close)
                {
                    lastCloseStatus = (int)(socket.CloseStatus ?? WebSocketCloseStatus.Empty);
                    lastCloseReason = string.IsNullOrEmpty(socket.CloseStatusDescription) ? null : socket.CloseStatusDescription;
                    return null;
                }

                // Text and binary alike: binary frames are the CBOR of compressed subscriptions.
                length += result.Count;
                if (length > maxBytes)
                {
                    // Over the limit: the rest is read into the one buffer and forgotten, so a
                    // hostile frame costs no memory and the connection stays usable.
                    Return(ref assembly);
                    assembled = 0;
                    if (result.EndOfMessage)
                    {
                        skipped?.Invoke(OversizedMessage.Describe(Uri, length, maxBytes));
                        length = 0;
                    }

                    continue;
                }

                if (assembly is null)
                {
                    if (result.EndOfMessage)
                    {
                        // The common case: the whole message in one read, copied once.
                        return buffer.AsSpan(0, result.Count).ToArray();
                    }

                    assembly = ArrayPool<byte>.Shared.Rent(2 * ReceiveChunk);
                    buffer.AsSpan(0, result.Count).CopyTo(assembly);
                    assembled = result.Count;
                    continue;
                }

                assembled += result.Count;
                if (result.EndOfMessage)
                {
                    return assembly.AsSpan(0, assembled).ToArray();
                }
            }
        }
        catch (WebSocketException e) when (e.WebSocketErrorCode == WebSocketError.Faulted && e.InnerException is null)
        {
            // ClientWebSocket checks the UTF-8 of every text message and, as RFC 6455 §8.1
            // requires, ends the connection (close code 1007) at the first bad byte: it cannot be
            // skipped like malformed JSON. Its exception carries no detail, so this reason names
            // the usual cause rather than letting it pass for an ordinary close by the server.
            throw new RosConnectionException(Uri, "the server sent a text message that is not valid UTF-8 (or another frame the WebSocket layer refuses), and the WebSocket layer ended the connection", e);
        }
        catch (WebSocketException)
        {
            // A reset or an abrupt end: the connection is over, which the caller learns from null.
            lastCloseStatus = 1006;
            return null;
        }
        finally
        {
            Return(ref assembly);
        }
    }

    // At least a receive chunk free after the assembled bytes, in a pooled array twice as large when not.
    private static Memory<byte> Room(ref byte[] assembly, int assembled)
    {
        if (assembly.Length - assembled < ReceiveChunk)
        {
            byte[] larger = ArrayPool<byte>.Shared.Rent((int)Math.Min((long)assembly.Length * 2, int.MaxValue));
            assembly.AsSpan(0, assembled).CopyTo(larger);
            ArrayPool<byte>.Shared.Return(assembly);
            assembly = larger;
        }

        return assembly.AsMemory(assembled);
    }

    private static void Return(ref byte[]? assembly)
    {
        if (assembly is not null)
        {
            ArrayPool<byte>.Shared.Return(assembly);
            assembly = null;
        }
    }

    /// <inheritdoc />
    public async Task CloseAsync(CancellationToken cancellationToken)
    {
        if (socket.State is WebSocketState.Open or WebSocketState.CloseReceived)
        {
            try
            {
                await socket.CloseOutputAsync(WebSocketCloseStatus.NormalClosure, "closing", cancellationToken).ConfigureAwait(false);
            }
            catch (Exception e) when (e is WebSocketException or OperationCanceledException or ObjectDisposedException)
            {
                socket.Abort();
            }
        }
    }

    /// <inheritdoc />
    public ValueTask DisposeAsync()
    {
        socket.Dispose();
#if NET7_0_OR_GREATER
        invoker?.Dispose();
#endif
        return default;
    }
}

namespace RosSharp.RosBridgeClient.Protocols;

using System;
using System.Net.Security;
using System.Text;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Internal;
using WebSocketSharp;

/// <summary>
/// The transport on websocket-sharp, the library ROS# users on older Unity versions know.
/// websocket-sharp is event-driven; its events feed a channel that <see cref="ReceiveAsync"/> reads.
/// </summary>
/// <remarks>
/// websocket-sharp assembles each message whole before it raises its event and has no size
/// limit, so a message cannot be bounded while it is read here: one longer than
/// <see cref="RosSocketOptions.MaxMessageSize"/> bytes is dropped, with a warning that names its
/// size, only after websocket-sharp has held it in memory. <see cref="WebSocketNetProtocol"/>
/// bounds messages as they arrive.
/// </remarks>
public sealed class WebSocketSharpProtocol : IProtocol, IBoundedReceiver, IServerCloseReport, INonRetainingSender
{
    private static readonly UTF8Encoding Utf8 = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);
    private WebSocket socket;
    private Channel<byte[]?> received = NewInbox();
    private bool used;
    private volatile string? lastError;
    private volatile Exception? lastException;
    private Task? connecting;
    private long maxBytes = long.MaxValue;
    private volatile Action<string>? skipped;
    private volatile int lastCloseStatus; // 0 until the connection ends
    private volatile string? lastCloseReason;

    /// <summary>A transport to <paramref name="uri"/>, for example <c>ws://localhost:9090</c>.</summary>
    public WebSocketSharpProtocol(string uri)
        : this(new Uri(uri ?? throw new ArgumentNullException(nameof(uri))))
    {
    }

    /// <summary>A transport to <paramref name="uri"/>.</summary>
    public WebSocketSharpProtocol(Uri uri)
    {
        Uri = uri ?? throw new ArgumentNullException(nameof(uri));
        if (uri.Scheme != "ws" && uri.Scheme != "wss")
        {
            throw new ArgumentException($"A rosbridge address starts with ws:// or wss://, not {uri.Scheme}://.", nameof(uri));
        }

        socket = Open();
    }

    /// <inheritdoc />
    public Uri Uri { get; }

    /// <summary>
    /// Accepts or refuses the server's TLS certificate for <c>wss://</c>. Unset, the system's
    /// validation applies; set it only to trust a test certificate.
    /// </summary>
    public RemoteCertificateValidationCallback? RemoteCertificateValidationCallback { get; set; }

    /// <inheritdoc />
    public bool IsAlive => socket.ReadyState == WebSocketState.Open;

    /// <inheritdoc />
    int? IServerCloseReport.LastCloseStatus => lastCloseStatus is 0 ? null : lastCloseStatus;

    /// <inheritdoc />
    string? IServerCloseReport.LastCloseReason => lastCloseReason;

    /// <inheritdoc />
    void IBoundedReceiver.Limit(long maxBytes, Action<string> skipped)
    {
        Interlocked.Exchange(ref this.maxBytes, maxBytes);
        this.skipped = skipped;
    }

    private static Channel<byte[]?> NewInbox() => Channel.CreateUnbounded<byte[]?>(new UnboundedChannelOptions { SingleReader = true });

    private WebSocket Open()
    {
        var socket = new WebSocket(Uri.ToString());
        Channel<byte[]?> inbox = received;
        // A failed connect raises no OnError in this websocket-sharp build: its only trace is a
        // Fatal log line whose first line is the exception ("...SocketException (111): Connection refused ...").
        socket.Log.Output = (data, _) =>
        {
            if (data.Level >= LogLevel.Error)
            {
                lastError = FirstLine(data.Message);
            }
        };
        socket.OnMessage += (_, e) =>
        {
            // Binary frames too: they are the CBOR of compressed subscriptions.
            if (!e.IsText && !e.IsBinary)
            {
                return;
            }

            // The bytes websocket-sharp assembled, handed on as they are: no copy, no string.
            byte[] bytes = WebSocketSharpMessage.BytesOf(e);
            long limit = Interlocked.Read(ref maxBytes);
            if (bytes.LongLength > limit)
            {
                skipped?.Invoke(OversizedMessage.Describe(Uri, bytes.LongLength, limit));
                return;
            }

            inbox.Writer.TryWrite(bytes);
        };
        socket.OnError += (_, e) =>
        {
            // The message is generic ("An exception has occurred while connecting."); the cause is in the exception.
            lastException = e.Exception;
            lastError = e.Message;
        };
        socket.OnClose += (sender, e) =>
        {
            // Only the current connection's end counts, not a late event of an old one.
            if (ReferenceEquals(sender, this.socket))
            {
                lastCloseStatus = (int)e.Code;
                lastCloseReason = string.IsNullOrEmpty(e.Reason) ? null : e.Reason;
            }

            inbox.Writer.TryComplete();
        };
        return socket;
    }

    /// <inheritdoc />
    /// <remarks>Called again after a connection has ended, it opens a new one, so a <see cref="RosSocket"/> can reconnect.</remarks>
    public async Task ConnectAsync(CancellationToken cancellationToken)
    {
        if (used)
        {
            // Each connection gets its own websocket-sharp socket and inbox, so nothing of the
            // old one (a late close event, a message in flight) reaches the new one.
            if (connecting is null || connecting.IsCompleted)
            {
                // An abandoned connect disposes its socket itself when it ends. Dispose waits for
                // the server's close frame, up to the socket's WaitTime (5 s): a server that went
                // silent would hold up the new connection that long, so it closes on its own.
                IDisposable old = socket;
                _ = Task.Run(old.Dispose, CancellationToken.None).ContinueWith(
                    t => _ = t.Exception,
                    CancellationToken.None,
                    TaskContinuationOptions.OnlyOnFaulted,
                    TaskScheduler.Default);
            }

            received.Writer.TryComplete();
            received = NewInbox();
            socket = Open();
            lastError = null;
            lastException = null;
        }

        lastCloseStatus = 0;
        lastCloseReason = null;

        used = true;
        if (Uri.Scheme == "wss")
        {
            // websocket-sharp's own default trusts every certificate; keep the system's verdict unless the caller opts out.
            socket.SslConfiguration.ServerCertificateValidationCallback = RemoteCertificateValidationCallback
                ?? ((_, _, _, errors) => errors == SslPolicyErrors.None);

            // Its default asks for TLS 1.0 only, which current servers refuse; let the system pick (TLS 1.2/1.3).
            socket.SslConfiguration.EnabledSslProtocols = System.Security.Authentication.SslProtocols.None;
        }

        // websocket-sharp connects synchronously; keep that off the caller's thread.
        WebSocket opening = socket;
        Task connect = Task.Run(opening.Connect, CancellationToken.None);
        connecting = connect;
        Task finished = await Task.WhenAny(connect, Task.Delay(Timeout.Infinite, cancellationToken)).ConfigureAwait(false);
        if (finished != connect)
        {
            // Connect cannot be interrupted and holds websocket-sharp's state lock, so Close or
            // Dispose now would block until it ends (up to 90 s against a silent server). It
            // disposes the socket it was opening, not the field: by the time it ends, a later
            // ConnectAsync may have put a live connection there.
            _ = connect.ContinueWith(_ => ((IDisposable)opening).Dispose(), CancellationToken.None, TaskContinuationOptions.None, TaskScheduler.Default);
            cancellationToken.ThrowIfCancellationRequested();
        }

        try
        {
            await connect.ConfigureAwait(false);
        }
        catch (Exception e) when (e is WebSocketException or InvalidOperationException)
        {
            throw new RosConnectionException(Uri, RosConnectionException.Describe(e), e);
        }

        if (socket.ReadyState != WebSocketState.Open)
        {
            Exception? cause = lastException;
            throw new RosConnectionException(
                Uri,
                cause is not null ? RosConnectionException.Describe(cause) : RosConnectionException.Describe(lastError ?? "the connection was not opened"),
                cause);
        }
    }

    /// <inheritdoc />
    public Task SendAsync(ReadOnlyMemory<byte> utf8Text, CancellationToken cancellationToken)
    {
        if (socket.ReadyState != WebSocketState.Open)
        {
            throw new RosConnectionException(Uri, "the connection is not open");
        }

        // websocket-sharp sends a string as a text frame and bytes as a binary frame; rosbridge
        // expects text. The string round trip is exact because the bytes are our own UTF-8.
#if NET5_0_OR_GREATER
        string text = Utf8.GetString(utf8Text.Span);
#else
        string text = Utf8.GetString(utf8Text.ToArray());
#endif
        // websocket-sharp's SendAsync and CloseAsync use Delegate.BeginInvoke, which .NET Core and
        // later do not support (PlatformNotSupportedException), so the blocking calls run on the pool.
        return Task.Run(
            () =>
            {
                try
                {
                    socket.Send(text);
                }
                catch (InvalidOperationException e)
                {
                    throw new RosConnectionException(Uri, "the connection broke while sending: " + e.Message, e);
                }

                // A failed send does not throw; websocket-sharp reports it through OnError and closes.
                if (socket.ReadyState != WebSocketState.Open)
                {
                    throw new RosConnectionException(Uri, "the connection broke while sending" + (lastError is { } error ? ": " + error.TrimEnd('.') : ""), lastException);
                }
            },
            cancellationToken);
    }

    /// <inheritdoc />
    public async Task<byte[]?> ReceiveAsync(CancellationToken cancellationToken)
    {
        try
        {
            return await received.Reader.ReadAsync(cancellationToken).ConfigureAwait(false);
        }
        catch (ChannelClosedException)
        {
            return null;
        }
    }

    /// <inheritdoc />
    public async Task CloseAsync(CancellationToken cancellationToken)
    {
        if (socket.ReadyState == WebSocketState.Open)
        {
            // Close waits for the server's close frame, at most the socket's WaitTime.
            Task close = Task.Run(() => socket.Close(CloseStatusCode.Normal), CancellationToken.None);
            if (await Task.WhenAny(close, Task.Delay(Timeout.Infinite, cancellationToken)).ConfigureAwait(false) == close)
            {
                await close.ConfigureAwait(false);
            }
            else
            {
                _ = close.ContinueWith(t => _ = t.Exception, CancellationToken.None, TaskContinuationOptions.OnlyOnFaulted, TaskScheduler.Default);
                cancellationToken.ThrowIfCancellationRequested();
            }
        }
    }

    /// <inheritdoc />
    public ValueTask DisposeAsync()
    {
        // An abandoned connect disposes the socket itself when it ends; see ConnectAsync.
        if (connecting is null || connecting.IsCompleted)
        {
            ((IDisposable)socket).Dispose();
        }

        received.Writer.TryComplete();
        return default;
    }

    private static string FirstLine(string text)
    {
        int end = text.IndexOfAny(new[] { '\r', '\n' });
        return end < 0 ? text : text.Substring(0, end);
    }
}

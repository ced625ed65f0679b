namespace RosSharp.RosBridgeClient.Protocols;

using System;
using System.Net.Security;
using System.Text;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;
using WebSocketSharp;

/// <summary>
/// The transport on websocket-sharp, the library ROS# users on older Unity versions know.
/// websocket-sharp is event-driven; its events feed a channel that <see cref="ReceiveAsync"/> reads.
/// </summary>
public sealed class WebSocketSharpProtocol : IProtocol
{
    private static readonly UTF8Encoding Utf8 = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);
    private readonly WebSocket socket;
    private readonly Channel<byte[]?> received = Channel.CreateUnbounded<byte[]?>(new UnboundedChannelOptions { SingleReader = true });
    private string? lastError;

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

        socket = new WebSocket(uri.ToString());
        socket.Log.Output = (_, _) => { };
        socket.OnMessage += (_, e) =>
        {
            if (e.IsText || e.IsBinary)
            {
                received.Writer.TryWrite(e.RawData);
            }
        };
        socket.OnError += (_, e) => lastError = e.Message;
        socket.OnClose += (_, _) => received.Writer.TryComplete();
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
    public async Task ConnectAsync(CancellationToken cancellationToken)
    {
        if (Uri.Scheme == "wss" && RemoteCertificateValidationCallback is not null)
        {
            socket.SslConfiguration.ServerCertificateValidationCallback = RemoteCertificateValidationCallback;
        }

        // websocket-sharp connects synchronously; keep that off the caller's thread.
        Task connect = Task.Run(socket.Connect, CancellationToken.None);
        Task finished = await Task.WhenAny(connect, Task.Delay(Timeout.Infinite, cancellationToken)).ConfigureAwait(false);
        if (finished != connect)
        {
            _ = connect.ContinueWith(_ => socket.Close(), TaskScheduler.Default);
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
            throw new RosConnectionException(Uri, RosConnectionException.Describe(lastError ?? "the connection was not opened"));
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
        var sent = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.SendAsync(text, ok =>
        {
            if (ok)
            {
                sent.TrySetResult(true);
            }
            else
            {
                sent.TrySetException(new RosConnectionException(Uri, "the connection broke while sending"));
            }
        });
        return sent.Task;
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
    public Task CloseAsync(CancellationToken cancellationToken)
    {
        if (socket.ReadyState == WebSocketState.Open)
        {
            var closed = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
            socket.OnClose += (_, _) => closed.TrySetResult(true);
            socket.CloseAsync(CloseStatusCode.Normal);
            return Task.WhenAny(closed.Task, Task.Delay(Timeout.Infinite, cancellationToken));
        }

        return Task.CompletedTask;
    }

    /// <inheritdoc />
    public ValueTask DisposeAsync()
    {
        ((IDisposable)socket).Dispose();
        received.Writer.TryComplete();
        return default;
    }
}

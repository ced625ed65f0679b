namespace RosSharp.Bridge;

using System;
using System.Buffers;
using System.Net.WebSockets;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// One client of the bridge: a read loop that hands each message to the dispatcher, and a single
/// writer loop that drains this client's send queue. Other clients only ever enqueue here, so a
/// slow or stalled socket delays nobody but its own client.
/// </summary>
internal sealed class BridgeConnection
{
    private const int ReceiveChunk = 16 * 1024;

    // Past this, a buffer grown for one large message is dropped rather than kept for the next.
    private const int RetainedBuffer = 1024 * 1024;

    // How long a closing connection may take to flush its queue and finish the close handshake.
    private static readonly TimeSpan CloseGrace = TimeSpan.FromSeconds(1);

    private readonly WebSocket socket;
    private readonly OperationDispatcher dispatcher;
    private readonly ISerializer serializer;
    private readonly ILogger logger;
    private readonly long maxMessageSize;
    private readonly CancellationTokenSource abort = new();

    // Unbounded for now; a bound goes here (BoundedChannelOptions) and Send reports a full queue
    // through its return value, which every caller already treats as "not delivered".
    private readonly Channel<byte[]> outgoing = Channel.CreateUnbounded<byte[]>(new UnboundedChannelOptions { SingleReader = true });
    private StatusLevel statusLevel = StatusLevel.Error;

    public BridgeConnection(long number, string remote, WebSocket socket, OperationDispatcher dispatcher, ISerializer serializer, RosBridgeServerOptions options, ILogger logger)
    {
        Number = number;
        Remote = remote;
        this.socket = socket;
        this.dispatcher = dispatcher;
        this.serializer = serializer;
        this.logger = logger;
        maxMessageSize = options.MaxMessageSize;
        Fragments = new FragmentAssembler(options.MaxMessageSize, options.FragmentTimeout);
    }

    /// <summary>The bridge's number for this client, for logs.</summary>
    public long Number { get; }

    /// <summary>The client's address.</summary>
    public string Remote { get; }

    /// <summary>This client's open <c>fragment</c> series; touched only by its read loop.</summary>
    public FragmentAssembler Fragments { get; }

    /// <summary>The least severe <c>status</c> level this client wants (rosbridge's default is <c>error</c>).</summary>
    public StatusLevel StatusLevel
    {
        get => Volatile.Read(ref statusLevel);
        set => Volatile.Write(ref statusLevel, value);
    }

    /// <summary>Queues one serialized message; <c>false</c> when the connection is closing.</summary>
    public bool Send(byte[] utf8Json) => outgoing.Writer.TryWrite(utf8Json);

    /// <summary>Serializes and queues one envelope; <c>false</c> when the connection is closing.</summary>
    public bool Send<T>(T envelope) => Send(serializer.Serialize(envelope));

    /// <summary>Sends a <c>status</c> message if the client's <c>set_level</c> admits its level.</summary>
    public void SendStatus(StatusLevel level, string text, string? id)
    {
        if (StatusLevel.Admits(level))
        {
            Send(new StatusMessage { id = id, level = level.Name, msg = text });
        }
    }

    /// <inheritdoc />
    public override string ToString() => $"client {Number}";

    /// <summary>Serves the client until it leaves, the socket breaks or <paramref name="stopping"/> fires; then tells the routers it is gone.</summary>
    public async Task RunAsync(CancellationToken stopping)
    {
        Task writer = WriteLoopAsync();
        string reason;
        using (stopping.Register(static state => ((BridgeConnection)state!).outgoing.Writer.TryComplete(), this))
        {
            try
            {
                reason = await ReadLoopAsync().ConfigureAwait(false);
                if (stopping.IsCancellationRequested)
                {
                    reason = "the bridge is stopping";
                }
            }
            catch (OperationCanceledException)
            {
                reason = stopping.IsCancellationRequested ? "the bridge is stopping" : "the connection was closed";
            }
            catch (WebSocketException e)
            {
                reason = "the connection broke: " + e.Message;
            }
            finally
            {
                // Others' goals, calls and subscriptions involving this client end before it is gone.
                dispatcher.Disconnected(this);
                outgoing.Writer.TryComplete();
                TryCancelAfter(CloseGrace);
            }

            await writer.ConfigureAwait(false);
        }

        abort.Dispose();
        logger.LogInformation("Client {Number} ({Remote}) disconnected: {Reason}.", Number, Remote, reason);
    }

    private async Task<string> ReadLoopAsync()
    {
        var message = new ArrayBufferWriter<byte>(ReceiveChunk);
        byte[] discard = new byte[ReceiveChunk];
        long length = 0;
        bool tooLarge = false;
        while (true)
        {
            Memory<byte> space = tooLarge ? discard : message.GetMemory(ReceiveChunk);
            ValueWebSocketReceiveResult received = await socket.ReceiveAsync(space, abort.Token).ConfigureAwait(false);
            if (received.MessageType == WebSocketMessageType.Close)
            {
                return "closed by the client";
            }

            length += received.Count;
            if (!tooLarge)
            {
                message.Advance(received.Count);
                if (length > maxMessageSize)
                {
                    // Read the rest of it and throw it away, so the connection stays usable.
                    tooLarge = true;
                    message.ResetWrittenCount();
                }
            }

            if (!received.EndOfMessage)
            {
                continue;
            }

            if (tooLarge)
            {
                SendStatus(StatusLevel.Error, $"Refused a message of {length} bytes: the bridge accepts at most {maxMessageSize}.", null);
                logger.LogWarning("Client {Number} sent a message of {Length} bytes, over the limit of {Limit}; refused it.", Number, length, maxMessageSize);
            }
            else
            {
                // Binary frames are read as JSON text too: rosbridge clients send JSON either way.
                // Dispatch is synchronous and keeps no reference to the buffer, which is reused below.
                dispatcher.Dispatch(this, message.WrittenMemory);
            }

            length = 0;
            tooLarge = false;
            if (message.Capacity > RetainedBuffer)
            {
                message = new ArrayBufferWriter<byte>(ReceiveChunk);
            }
            else
            {
                message.ResetWrittenCount();
            }
        }
    }

    private async Task WriteLoopAsync()
    {
        try
        {
            while (await outgoing.Reader.WaitToReadAsync(abort.Token).ConfigureAwait(false))
            {
                while (outgoing.Reader.TryRead(out byte[]? item))
                {
                    await socket.SendAsync(item, WebSocketMessageType.Text, endOfMessage: true, abort.Token).ConfigureAwait(false);
                }
            }

            if (socket.State is WebSocketState.Open or WebSocketState.CloseReceived)
            {
                await socket.CloseOutputAsync(WebSocketCloseStatus.NormalClosure, "bye", abort.Token).ConfigureAwait(false);
            }

            // The client's answer to our close ends the read loop; one that never answers is cut off.
            TryCancelAfter(CloseGrace);
        }
        catch (Exception e) when (e is OperationCanceledException or WebSocketException or ObjectDisposedException)
        {
            // The socket is gone or being cut off; the read loop learns it and reports why.
            TryCancel();
        }
    }

    private void TryCancel()
    {
        try
        {
            abort.Cancel();
        }
        catch (ObjectDisposedException)
        {
            // Already over.
        }
    }

    private void TryCancelAfter(TimeSpan delay)
    {
        try
        {
            abort.CancelAfter(delay);
        }
        catch (ObjectDisposedException)
        {
            // Already over.
        }
    }
}

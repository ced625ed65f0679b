namespace RosSharp.Tests.Support;

using System;
using System.IO;
using System.Net.WebSockets;
using System.Text;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;
using Microsoft.AspNetCore.Connections;

/// <summary>
/// One client's connection to a <see cref="LoopbackBridge"/>: a read loop that records, and a
/// single writer that sends, because a WebSocket allows only one send at a time.
/// </summary>
public sealed class LoopbackConnection
{
    private static readonly UTF8Encoding StrictUtf8 = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);
    private readonly LoopbackBridge bridge;
    private readonly WebSocket socket;
    // Stands in the outbox for "send half of halfThenAbort, then cut the connection".
    private static readonly byte[] HalfMarker = new byte[1];
    private ReadOnlyMemory<byte> halfThenAbort;
    // Stands in the outbox for "send one text message of repeated.Chunk, repeated.Times times".
    private static readonly byte[] RepeatMarker = new byte[1];
    private (byte[] Chunk, int Times) repeated;
    private readonly Channel<(byte[] Bytes, TaskCompletionSource<bool> Sent)> outbox = Channel.CreateUnbounded<(byte[], TaskCompletionSource<bool>)>();
    private readonly TaskCompletionSource<bool> ended = new(TaskCreationOptions.RunContinuationsAsynchronously);

    internal LoopbackConnection(LoopbackBridge bridge, WebSocket socket)
    {
        this.bridge = bridge;
        this.socket = socket;
    }

    /// <summary>Completes when the connection has ended, for whatever reason.</summary>
    public Task Ended => ended.Task;

    /// <summary>Sends one text message; completes when it has been written.</summary>
    public Task SendAsync(string text)
    {
        var sent = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        if (!outbox.Writer.TryWrite((StrictUtf8.GetBytes(text), sent)))
        {
            sent.TrySetException(new InvalidOperationException("The connection has ended."));
        }

        return sent.Task;
    }

    /// <summary>
    /// Sends <paramref name="bytes"/> as one text frame exactly as they are, valid UTF-8 or not, as
    /// a faulty server might.
    /// </summary>
    public Task SendTextBytesAsync(byte[] bytes)
    {
        var sent = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        if (bytes.Length == 0 || !outbox.Writer.TryWrite((bytes, sent)))
        {
            sent.TrySetException(new InvalidOperationException(bytes.Length == 0 ? "An empty array means close here." : "The connection has ended."));
        }

        return sent.Task;
    }

    /// <summary>
    /// Sends the first half of <paramref name="text"/> as the start of a text message, then cuts
    /// the connection, as a server that crashes in the middle of a large message would.
    /// </summary>
    public Task SendHalfThenAbortAsync(string text)
    {
        byte[] bytes = StrictUtf8.GetBytes(text);
        halfThenAbort = bytes.AsMemory(0, bytes.Length / 2);
        var sent = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        outbox.Writer.TryWrite((HalfMarker, sent));
        return sent.Task;
    }

    /// <summary>
    /// Sends one text message made of <paramref name="chunk"/> <paramref name="times"/> times over,
    /// written chunk by chunk, so a huge message costs the sender no more than one chunk.
    /// </summary>
    public Task SendRepeatedAsync(byte[] chunk, int times)
    {
        repeated = (chunk, times);
        var sent = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        outbox.Writer.TryWrite((RepeatMarker, sent));
        return sent.Task;
    }

    /// <summary>Cuts the connection without a close handshake.</summary>
    public void Abort()
    {
        outbox.Writer.TryComplete();
        if (ended.Task.IsCompleted)
        {
            return;
        }

        try
        {
            // The WebSocket, not the HttpContext: Kestrel may be recycling the context of a
            // request that has just ended, and aborting that races with it.
            socket.Abort();
        }
        catch (ObjectDisposedException)
        {
            // The request ended while we were deciding; nothing is left to cut.
        }
    }

    /// <summary>Sends a close frame after what is queued, as a server shutting down politely does.</summary>
    public async Task CloseAsync()
    {
        var sent = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        // An empty array in the outbox means "close here", after the messages queued before it.
        outbox.Writer.TryWrite((Array.Empty<byte>(), sent));
        outbox.Writer.TryComplete();
        await sent.Task.ConfigureAwait(false);
    }

    internal async Task RunAsync(CancellationToken aborted)
    {
        Task writing = WriteLoopAsync(aborted);
        try
        {
            await ReadLoopAsync(aborted).ConfigureAwait(false);
        }
        catch (Exception e) when (e is WebSocketException or OperationCanceledException or IOException or ConnectionAbortedException)
        {
            // The client went away or the test cut the connection; both are ordinary endings here.
        }
        finally
        {
            outbox.Writer.TryComplete();
            await writing.ConfigureAwait(false);
            ended.TrySetResult(true);
        }
    }

    private async Task ReadLoopAsync(CancellationToken aborted)
    {
        var buffer = new byte[64 * 1024];
        using var message = new MemoryStream();
        while (true)
        {
            ValueWebSocketReceiveResult result = await socket.ReceiveAsync(buffer.AsMemory(), aborted).ConfigureAwait(false);
            if (result.MessageType == WebSocketMessageType.Close)
            {
                if (socket.State == WebSocketState.CloseReceived)
                {
                    await socket.CloseOutputAsync(WebSocketCloseStatus.NormalClosure, "bye", aborted).ConfigureAwait(false);
                }

                return;
            }

            message.Write(buffer, 0, result.Count);
            if (!result.EndOfMessage)
            {
                continue;
            }

            if (result.MessageType == WebSocketMessageType.Binary)
            {
                bridge.RecordBinary();
            }

            string text;
            try
            {
                text = StrictUtf8.GetString(message.GetBuffer(), 0, (int)message.Length);
            }
            catch (DecoderFallbackException e)
            {
                bridge.RecordError("A message that is not UTF-8 arrived: " + e.Message);
                message.SetLength(0);
                continue;
            }

            message.SetLength(0);
            bridge.Record(text);
            if (bridge.OnText is { } script)
            {
                try
                {
                    await script(this, text).ConfigureAwait(false);
                }
                catch (Exception e) when (e is not OperationCanceledException)
                {
                    bridge.RecordError("The bridge's script threw: " + e);
                }
            }
        }
    }

    private async Task WriteLoopAsync(CancellationToken aborted)
    {
        await foreach ((byte[] bytes, TaskCompletionSource<bool> sent) in outbox.Reader.ReadAllAsync(CancellationToken.None).ConfigureAwait(false))
        {
            try
            {
                if (ReferenceEquals(bytes, HalfMarker))
                {
                    await socket.SendAsync(halfThenAbort, WebSocketMessageType.Text, endOfMessage: false, aborted).ConfigureAwait(false);
                    sent.TrySetResult(true);
                    Abort();
                    return;
                }

                if (ReferenceEquals(bytes, RepeatMarker))
                {
                    (byte[] chunk, int times) = repeated;
                    for (int i = 0; i < times; i++)
                    {
                        await socket.SendAsync(chunk, WebSocketMessageType.Text, endOfMessage: i == times - 1, aborted).ConfigureAwait(false);
                    }
                }
                else if (bytes.Length == 0)
                {
                    await socket.CloseOutputAsync(WebSocketCloseStatus.NormalClosure, "closing", aborted).ConfigureAwait(false);
                }
                else
                {
                    await socket.SendAsync(bytes, WebSocketMessageType.Text, endOfMessage: true, aborted).ConfigureAwait(false);
                }

                sent.TrySetResult(true);
            }
            catch (Exception e)
            {
                sent.TrySetException(e);
            }
        }
    }
}

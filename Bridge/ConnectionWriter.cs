namespace RosSharp.Bridge;

using System.Net.WebSockets;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// The one writer of a connection's socket: drains its send queue, each message whole, as a
/// binary CBOR frame, or as <c>fragment</c>s of the client's <see cref="FragmentSize"/>, and
/// counts what it sent.
/// </summary>
/// <remarks>
/// Needs no lock: only its own loop sends; the fragment size is set by the read loop and the
/// counters are read by the statistics, each a single value read and written atomically.
/// </remarks>
internal sealed class ConnectionWriter
{
    private readonly WebSocket socket;
    private readonly SendQueue outgoing;

    // 0 when messages go whole.
    private int fragmentSize;
    private long fragmentedMessages;
    private long sentMessages;

    /// <summary>The writer of <paramref name="outgoing"/> onto <paramref name="socket"/>, sending messages longer than <paramref name="fragmentSize"/> in fragments.</summary>
    public ConnectionWriter(WebSocket socket, SendQueue outgoing, int? fragmentSize)
    {
        this.socket = socket;
        this.outgoing = outgoing;
        this.fragmentSize = fragmentSize ?? 0;
    }

    /// <summary>The longest message, in characters, the client gets whole; <c>null</c> sends everything whole.</summary>
    public int? FragmentSize
    {
        get => Volatile.Read(ref fragmentSize) is int size and > 0 ? size : null;
        set => Volatile.Write(ref fragmentSize, value ?? 0);
    }

    /// <summary>How many messages have been handed to the socket so far.</summary>
    public long SentMessages => Interlocked.Read(ref sentMessages);

    /// <summary>How many messages went as <c>fragment</c> series.</summary>
    public long FragmentedMessages => Interlocked.Read(ref fragmentedMessages);

    /// <summary>Sends what is queued until the queue is completed and empty.</summary>
    public async Task DrainAsync(CancellationToken cancellationToken)
    {
        while (await outgoing.WaitToReadAsync(cancellationToken).ConfigureAwait(false))
        {
            while (outgoing.TryDequeue(out byte[] item))
            {
                await SendWholeOrInFragmentsAsync(item, cancellationToken).ConfigureAwait(false);
                Interlocked.Increment(ref sentMessages);
            }
        }
    }

    private async Task SendWholeOrInFragmentsAsync(byte[] item, CancellationToken cancellationToken)
    {
        // The queue holds bytes without their kind; JSON text always starts with '{', the CBOR
        // frames of compressed subscriptions with a map byte (0xA0–0xBF). CBOR goes binary and
        // whole, as rosbridge sends it: a fragment carries a slice of JSON text.
        if (CborToJson.IsCborMap(item))
        {
            await socket.SendAsync(item, WebSocketMessageType.Binary, endOfMessage: true, cancellationToken).ConfigureAwait(false);
            return;
        }

        if (FragmentSize is not int size || FragmentWriter.Split(item, size) is not { } fragments)
        {
            await socket.SendAsync(item, WebSocketMessageType.Text, endOfMessage: true, cancellationToken).ConfigureAwait(false);
            return;
        }

        Interlocked.Increment(ref fragmentedMessages);
        foreach (byte[] fragment in fragments)
        {
            await socket.SendAsync(fragment, WebSocketMessageType.Text, endOfMessage: true, cancellationToken).ConfigureAwait(false);
        }
    }
}

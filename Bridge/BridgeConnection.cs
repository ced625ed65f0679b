namespace RosSharp.Bridge;

using System;
using System.Buffers;
using System.Collections.Concurrent;
using System.Globalization;
using System.Net.WebSockets;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeProtocol.Buffers;
using RosSharp.RosBridgeProtocol.Compression;
using RosSharp.RosBridgeProtocol.Fragments;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// One client of the bridge: a read loop that hands each message to the dispatcher, and a single
/// writer loop that drains this client's send queue. Other clients only ever enqueue here, so a
/// slow or stalled socket delays its own client and, for a bounded time, those whose messages
/// fill its queue (backpressure, see <see cref="RosBridgeServerOptions.SendQueueWait"/>).
/// </summary>
/// <remarks>
/// Composed of parts that each keep their own state: <see cref="ConnectionAdmission"/> (its slot
/// and authentication), <see cref="ConnectionWriter"/> (the socket's one writer),
/// <see cref="SenderPacing"/> (waiting for the receivers it backs up),
/// <see cref="DropReporter"/> (telling it what it lost) and <see cref="IdleTimeout"/>.
/// What stays here is the read loop, the close, and the lifetime that ties them together.
/// </remarks>
internal sealed class BridgeConnection
{
    private const int ReceiveChunk = 16 * 1024;

    // Past this, a buffer grown for one large message is dropped rather than kept for the next.
    private const int RetainedBuffer = 1024 * 1024;

    // How long a closing connection may take to flush its queue and finish the close handshake.
    private static readonly TimeSpan CloseGrace = TimeSpan.FromSeconds(1);

    // ROS 2 action feedback goes out on a topic with the default QoS, keep-last 10 (rcl_action's
    // default feedback QoS is rmw_qos_profile_default): a lagging client keeps the newest 10 of
    // each action's feedback, as a lagging ROS 2 subscriber would.
    private const int FeedbackQueueLength = 10;

    private readonly WebSocket socket;
    private readonly OperationDispatcher dispatcher;
    private readonly ISerializer serializer;
    private readonly ILogger logger;
    private readonly long maxMessageSize;
    private readonly CancellationTokenSource abort = new();
    private readonly RepeatLimiter repeats;

    // Any thread queues here (see SendQueue); only the writer dequeues.
    private readonly SendQueue outgoing;
    private readonly ConnectionWriter writer;
    private readonly ConnectionAdmission admission;
    private readonly SenderPacing pacing;
    private readonly DropReporter drops;
    private readonly IdleTimeout idle;
    private readonly TimeSpan authenticationTimeout;
    private readonly TimeProvider clock;
    private readonly ConcurrentDictionary<string, SendQueue.Lane> feedbackLanes = new(StringComparer.Ordinal);
    private StatusLevel statusLevel = StatusLevel.Error;

    // Set once when the bridge decides to end this connection itself; read by both loops.
    private volatile Refusal? refusal;

    /// <summary>
    /// A connection that already holds a slot in <paramref name="slots"/>: a pending one when
    /// <paramref name="options"/> require authentication, a client slot otherwise.
    /// </summary>
    public BridgeConnection(long number, string remote, WebSocket socket, OperationDispatcher dispatcher, ISerializer serializer, RosBridgeServerOptions options, ConnectionSlots slots, ILogger logger, TimeProvider? clock = null)
    {
        Number = number;
        Remote = remote;
        this.clock = clock ?? TimeProvider.System;
        this.socket = socket;
        this.dispatcher = dispatcher;
        this.serializer = serializer;
        this.logger = logger;
        maxMessageSize = options.MaxMessageSize;
        authenticationTimeout = options.AuthenticationTimeout;
        outgoing = new SendQueue(options.MaxSendQueueBytes);
        writer = new ConnectionWriter(socket, outgoing, options.FragmentSize);
        admission = new ConnectionAdmission(slots, pendingSlot: options.AuthenticationSecret is not null);
        pacing = new SenderPacing(number, options.SendQueueWait, this.clock, logger, options.MaxSendQueueBytes);
        drops = new DropReporter(number, remote, options.MaxSendQueueBytes, () => outgoing.Dropped, text => SendStatus(StatusLevel.Warning, text, null), logger, options.RepeatedWarningInterval, this.clock);
        idle = new IdleTimeout(options.IdleTimeout, this.clock);
        Fragments = new FragmentAssembler(options.MaxMessageSize, options.FragmentTimeout, inArrivalOrder: true);
        repeats = new RepeatLimiter(options.RepeatedWarningInterval);
    }

    /// <summary>
    /// Whether a warning of <paramref name="kind"/> about this client's input is to be logged now;
    /// a client repeating bad input without bound gets one line per kind and interval, after a
    /// summary line of those held back.
    /// </summary>
    public bool AdmitWarning(string kind)
    {
        if (!repeats.Admit(kind, out string? summary))
        {
            return false;
        }

        if (summary is not null)
        {
            logger.LogWarning("Client {Number}: {Summary}", Number, summary);
        }

        return true;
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

    /// <summary>
    /// The longest message, in characters, this client gets whole; longer ones go as
    /// <c>fragment</c>s of this size. <c>null</c> sends everything whole. rosbridge keeps one such
    /// value per connection, set by a <c>fragment_size</c> in any message the client sends.
    /// </summary>
    public int? FragmentSize
    {
        get => writer.FragmentSize;
        set => writer.FragmentSize = value;
    }

    /// <summary>Whether the client has passed the <c>auth</c> check (always <c>false</c> on a bridge without a secret).</summary>
    public bool IsAuthenticated => admission.IsAuthenticated;

    /// <summary>How many topic and feedback messages this client lost because it did not keep up.</summary>
    public long DroppedMessages => outgoing.Dropped;

    /// <summary>How many messages the writer has handed to this client's socket so far.</summary>
    public long SentMessages => writer.SentMessages;

    /// <summary>How many bytes wait in this client's send queue now.</summary>
    public long QueuedBytes => outgoing.Bytes;

    /// <summary>How many messages went to this client as <c>fragment</c> series.</summary>
    public long FragmentedMessages => writer.FragmentedMessages;

    /// <summary>How many messages wait in this client's send queue now.</summary>
    public int QueuedMessages => outgoing.Count;

    /// <summary>Whether this connection holds a pending slot (it has to authenticate yet) rather than a client slot.</summary>
    public bool HoldsPendingSlot => admission.HoldsPendingSlot;

    /// <summary>
    /// Records that the client passed the <c>auth</c> check, trading its pending slot for a
    /// client slot. <c>false</c> when it is being closed instead: its deadline passed first, or
    /// the bridge already serves <see cref="RosBridgeServerOptions.MaxClients"/> clients (then it
    /// is closed with 1013 and a warning is logged).
    /// </summary>
    public bool MarkAuthenticated() => admission.TryAuthenticate(() =>
    {
        logger.LogWarning("Refused client {Number} ({Remote}) after it authenticated: the bridge already serves its maximum of {MaxClients} clients.", Number, Remote, admission.MaxClients);
        Close(ConnectionSlots.TryAgainLater, ConnectionSlots.FullReason(admission.MaxClients));
    });

    /// <summary>Serializes and queues one ROS 2 action feedback message of <paramref name="action"/>, which may be dropped as topic traffic is (see <see cref="SendDroppable(byte[], SendQueue.Lane)"/>).</summary>
    public bool SendFeedback<T>(string action, T envelope) => SendFeedback(action, serializer.Serialize(envelope));

    /// <summary>Queues one ROS 2 action feedback frame of <paramref name="action"/>, already written (see <see cref="SendFeedback{T}(string, T)"/>).</summary>
    public bool SendFeedback(string action, byte[] utf8Json) =>
        SendDroppable(utf8Json, feedbackLanes.GetOrAdd(action, static _ => new SendQueue.Lane(FeedbackQueueLength)));

    /// <summary>
    /// Queues one serialized message of <paramref name="lane"/> (a subscription) that may be
    /// dropped. Nothing is dropped while the send queue has room; when the client lags past its
    /// bound, the lane's oldest messages go first and it keeps its newest <c>queue_length</c>
    /// (see <see cref="SendQueue"/>): a slow subscriber must not hold the bridge's memory. Every
    /// drop is counted and reported (see <see cref="DropReporter"/>).
    /// </summary>
    public bool SendDroppable(byte[] utf8Json, SendQueue.Lane lane)
    {
        SendOutcome outcome = outgoing.EnqueueDroppable(utf8Json, lane);
        if (outcome is SendOutcome.QueuedAfterDropping or SendOutcome.Dropped)
        {
            drops.Dropped();
        }

        SenderPacing.Queued(Number, outgoing);

        return outcome is SendOutcome.Queued or SendOutcome.QueuedAfterDropping;
    }

    /// <summary>
    /// Serializes and queues one envelope that must not be lost (a reply, a goal, a status);
    /// <c>false</c> when the connection is closing. A client so far behind that these too pile
    /// past the queue's bounds is disconnected rather than silently missing one.
    /// </summary>
    public bool Send<T>(T envelope) => SendKept(serializer.Serialize(envelope));

    /// <summary>Queues one serialized message that must not be lost, as <see cref="Send{T}(T)"/> does.</summary>
    public bool SendKept(byte[] utf8Json)
    {
        SendOutcome outcome = outgoing.EnqueueKept(utf8Json);
        if (outcome == SendOutcome.Overflow)
        {
            logger.LogWarning("Client {Number} ({Remote}) let too many replies pile up unread; disconnecting it.", Number, Remote);
            Close(WebSocketCloseStatus.PolicyViolation, "too slow: the send queue is full", abortNow: true);
        }

        SenderPacing.Queued(Number, outgoing);
        return outcome == SendOutcome.Queued;
    }

    /// <summary>
    /// Ends the connection on the bridge's own initiative: nothing more it sends is handled, what
    /// is queued for it is flushed (unless <paramref name="abortNow"/>), then it gets a close
    /// frame with <paramref name="description"/> (at most 123 bytes, as WebSocket allows).
    /// </summary>
    public void Close(WebSocketCloseStatus status, string description, bool abortNow = false)
    {
        refusal ??= new Refusal(status, description);
        outgoing.Complete();
        if (abortNow)
        {
            TryCancel();
        }
    }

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
        Task writing = WriteLoopAsync();
        string reason;
        using (stopping.Register(static state => ((BridgeConnection)state!).outgoing.Complete(), this))
        using (HoldsPendingSlot ? clock.CreateTimer(static state => ((BridgeConnection)state!).AuthenticationDeadlinePassed(), this, authenticationTimeout, Timeout.InfiniteTimeSpan) : null)
        using (idle.Start(Idle))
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
                reason = stopping.IsCancellationRequested ? "the bridge is stopping" : refusal?.Description ?? "the connection was closed";
            }
            catch (WebSocketException e)
            {
                reason = "the connection broke: " + e.Message;
            }
            finally
            {
                // Others' goals, calls and subscriptions involving this client end before it is gone.
                dispatcher.Disconnected(this);
                outgoing.Complete();
                TryCancelAfter(CloseGrace);
            }

            await writing.ConfigureAwait(false);
        }

        abort.Dispose();
        drops.Stop();
        foreach (string summary in repeats.Flush())
        {
            logger.LogWarning("Client {Number}: {Summary}", Number, summary);
        }

        logger.LogInformation("Client {Number} ({Remote}) disconnected: {Reason}.", Number, Remote, reason);
    }

    private async Task<string> ReadLoopAsync()
    {
        // Rented: a large message's buffer goes back to the pool, and the next large one (an image
        // stream) grows into pooled arrays again instead of allocating and clearing new ones.
        var message = new PooledBufferWriter(ReceiveChunk);
        try
        {
            return await ReadMessagesAsync(message).ConfigureAwait(false);
        }
        finally
        {
            message.Release();
        }
    }

    private async Task<string> ReadMessagesAsync(PooledBufferWriter message)
    {
        byte[] discard = new byte[ReceiveChunk];
        long length = 0;
        bool tooLarge = false;
        while (true)
        {
            Memory<byte> space = tooLarge ? discard : message.GetMemory(ReceiveChunk);
            ValueWebSocketReceiveResult received = await ReceiveAsync(space).ConfigureAwait(false);
            idle.Received();
            if (received.MessageType == WebSocketMessageType.Close)
            {
                // What it sent before the close goes out as it would have unpaced, only later.
                while (pacing.HoldsAny)
                {
                    await pacing.ReleaseAsync(Dispatch, abort.Token).ConfigureAwait(false);
                }

                return refusal?.Description ?? "closed by the client";
            }

            length += received.Count;
            if (!tooLarge)
            {
                message.Advance(received.Count);
                if (length > maxMessageSize)
                {
                    // Read the rest of it and throw it away, so the connection stays usable.
                    tooLarge = true;
                    message.Clear();
                }
            }

            if (!received.EndOfMessage)
            {
                continue;
            }

            if (pacing.CanRelease)
            {
                // The wait is over: what it held goes first, in order.
                await pacing.ReleaseAsync(Dispatch, abort.Token).ConfigureAwait(false);
            }

            if (refusal is not null)
            {
                // Refused: what it still sends is read and ignored until it answers the close
                // frame (or the grace period cuts it off), so it does see the reason.
            }
            else if (tooLarge)
            {
                SendStatus(StatusLevel.Error, $"Refused a message of {length} bytes: the bridge accepts at most {maxMessageSize}.", null);
                if (AdmitWarning("Refused an oversized message"))
                {
                    logger.LogWarning("Client {Number} sent a message of {Length} bytes, over the limit of {Limit}; refused it.", Number, length, maxMessageSize);
                }
                dispatcher.Oversized(this);
            }
            else if (pacing.Holds(message.WrittenMemory.Span))
            {
                // Paced: a publish (anything but a call, goal or cancel) waits behind the wait under
                // way, in order; the loop reads on, so what passes is not stuck behind it.
                pacing.Hold(message.WrittenMemory);
                while (pacing.MustRelease)
                {
                    // Held as much as it may: reading stops, so TCP slows the sender.
                    await pacing.ReleaseAsync(Dispatch, abort.Token).ConfigureAwait(false);

                    // Time the bridge spent not reading is not the client's silence (IdleTimeout).
                    idle.Received();
                }
            }
            else
            {
                // Binary frames are read as JSON text too: rosbridge clients send JSON either way.
                // Dispatch is synchronous and keeps no reference to the buffer, which is reused below.
                using (pacing.BeginDispatch())
                {
                    dispatcher.Dispatch(this, message.WrittenMemory);
                }

                pacing.StartWaitIfDue(abort.Token);
            }

            length = 0;
            tooLarge = false;
            if (message.Capacity > RetainedBuffer)
            {
                // Back to the pool; the next message rents as it grows.
                message.Release();
            }
            else
            {
                message.Clear();
            }
        }
    }

    // Dispatches a message read earlier and held while the sender was paced.
    private void Dispatch(ReadOnlyMemory<byte> utf8Json) => dispatcher.Dispatch(this, utf8Json);

    // Receives the next frame; while messages are held, also lets them go the moment the wait
    // they are held behind ends, though the client sends nothing more.
    private async ValueTask<ValueWebSocketReceiveResult> ReceiveAsync(Memory<byte> space)
    {
        ValueTask<ValueWebSocketReceiveResult> receiving = socket.ReceiveAsync(space, abort.Token);
        if (receiving.IsCompleted || !pacing.HoldsAny)
        {
            return await receiving.ConfigureAwait(false);
        }

        Task<ValueWebSocketReceiveResult> next = receiving.AsTask();
        while (pacing.HoldsAny && !next.IsCompleted)
        {
            if (!pacing.CanRelease)
            {
                // Only the wait's end matters here; its failure is the release's to throw.
                Task ended = pacing.Pending!;
                await Task.WhenAny(next, ended).ConfigureAwait(false);
                continue;
            }

            await pacing.ReleaseAsync(Dispatch, abort.Token).ConfigureAwait(false);
        }

        return await next.ConfigureAwait(false);
    }

    private async Task WriteLoopAsync()
    {
        try
        {
            await writer.DrainAsync(abort.Token).ConfigureAwait(false);
            if (socket.State is WebSocketState.Open or WebSocketState.CloseReceived)
            {
                Refusal? refused = refusal;
                await socket.CloseOutputAsync(refused?.Status ?? WebSocketCloseStatus.NormalClosure, refused?.Description ?? "bye", abort.Token).ConfigureAwait(false);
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

    private void AuthenticationDeadlinePassed()
    {
        if (!admission.TryTimeOut())
        {
            return;
        }

        string seconds = authenticationTimeout.TotalSeconds.ToString("0.###", CultureInfo.InvariantCulture);
        logger.LogWarning("Client {Number} ({Remote}) did not authenticate within {Seconds} s; disconnecting it.", Number, Remote, seconds);
        Close(WebSocketCloseStatus.PolicyViolation, $"authentication timeout: no valid 'auth' within {seconds} s");
    }

    // The idle timeout passed with nothing from the client.
    private void Idle(TimeSpan timeout)
    {
        if (refusal is not null)
        {
            return;
        }

        string seconds = timeout.TotalSeconds.ToString("0.###", CultureInfo.InvariantCulture);
        logger.LogInformation("Client {Number} ({Remote}) sent nothing for {Seconds} s; disconnecting it.", Number, Remote, seconds);
        Close(WebSocketCloseStatus.PolicyViolation, $"idle: nothing received for {seconds} s");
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

    private sealed record Refusal(WebSocketCloseStatus Status, string Description);
}

namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;

/// <summary>
/// Backpressure on one client as a sender: when a message it sent took other clients' send
/// queues past their high-water mark, its publishes wait — held, and past a bound not read, so
/// TCP slows the client's sending — until their writers have taken them down to their low-water
/// mark, for at most <see cref="RosBridgeServerOptions.SendQueueWait"/>.
/// </summary>
/// <remarks>
/// <para>
/// Only the sender's publishes (and whatever else streams or sets up a stream) wait: while a wait
/// is under way the read loop reads on, dispatches a service call, a service response, an action
/// goal, an action result or a cancel at once (<see cref="PassesPacing"/>), and holds every other
/// message, in order, until the wait is over (<see cref="Hold"/>, <see cref="ReleaseAsync"/>). So a
/// sender flooding a slow subscriber still gets its calls answered, and its publishes keep their
/// order and still wait. What it holds is bounded (<see cref="MustRelease"/>): past the bound the
/// loop stops reading until the wait is over, so TCP still slows the sender.
/// </para>
/// <para>
/// Needs no lock: the receivers are noted while the sender's message is dispatched, which is
/// synchronous on its read loop, and handed to a wait by that same loop, which takes them all at
/// once before it awaits anything; the held messages are touched only by that loop.
/// </para>
/// </remarks>
internal sealed class SenderPacing
{
    // The sender whose message is being dispatched on this thread: dispatch is synchronous, so
    // whatever it queues for others (a publish, a call, a goal) is queued by that sender.
    [ThreadStatic]
    private static SenderPacing? dispatching;

    // The ops PassesPacing lets through; each is one exchange, not a stream.
    private static readonly byte[][] PassingOps =
    {
        "call_service"u8.ToArray(),
        "service_response"u8.ToArray(),
        "send_action_goal"u8.ToArray(),
        "cancel_action_goal"u8.ToArray(),
        "action_result"u8.ToArray(),
    };

    private readonly long number;
    private readonly TimeSpan wait;
    private readonly TimeProvider clock;
    private readonly ILogger logger;

    // The receivers whose send queues passed their high-water mark with what this sender's last
    // message queued for them; touched only by this sender's read loop.
    private readonly List<Receiver> backedUp = new();

    // The messages read while a wait was under way that may not overtake it, oldest first.
    private readonly Queue<byte[]> held = new();
    private readonly long maxHeldBytes;
    private long heldBytes;

    // The wait for the receivers this sender backed up, while the read loop reads on.
    private Task? pending;

    /// <summary>
    /// Pacing for client <paramref name="number"/>, which waits for at most <paramref name="wait"/>
    /// (zero: never) and holds at most about <paramref name="maxHeldBytes"/> of messages meanwhile.
    /// </summary>
    public SenderPacing(long number, TimeSpan wait, TimeProvider clock, ILogger logger, long maxHeldBytes = 0)
    {
        this.number = number;
        this.wait = wait;
        this.clock = clock;
        this.logger = logger;
        this.maxHeldBytes = maxHeldBytes;
    }

    /// <summary>Whether a wait is under way that the next message, unless it passes, must not overtake.</summary>
    public bool IsPaced => pending is not null;

    /// <summary>The wait under way, if any.</summary>
    public Task? Pending => pending;

    /// <summary>Whether the wait under way has ended, so what is held can go (<see cref="ReleaseAsync"/>).</summary>
    public bool CanRelease => pending is { IsCompleted: true };

    /// <summary>Whether more is held than the bound allows: the read loop must wait (<see cref="ReleaseAsync"/>) before it reads on.</summary>
    public bool MustRelease => held.Count > 0 && heldBytes > maxHeldBytes;

    /// <summary>Whether anything is held.</summary>
    public bool HoldsAny => held.Count > 0;

    /// <summary>Whether the read loop dispatches <paramref name="utf8Json"/> now, or holds it behind the wait under way.</summary>
    public bool Holds(ReadOnlySpan<byte> utf8Json) => pending is not null && !PassesPacing(utf8Json);

    /// <summary>Keeps a copy of <paramref name="utf8Json"/> (the read buffer is reused) until the wait under way is over.</summary>
    public void Hold(ReadOnlyMemory<byte> utf8Json)
    {
        held.Enqueue(utf8Json.ToArray());
        heldBytes += utf8Json.Length;
    }

    /// <summary>
    /// After a dispatch: if it backed a receiver up, a wait for it starts (with any under way), and
    /// the read loop reads on while it runs.
    /// </summary>
    public void StartWaitIfDue(CancellationToken cancellationToken)
    {
        if (!MustWait)
        {
            return;
        }

        Task started = WaitForReceiversAsync(cancellationToken).AsTask();
        pending = pending is null ? started : Task.WhenAll(pending, started);

        // Awaited by the read loop unless it ends first; then nobody must hear of a failure.
        _ = pending.ContinueWith(static t => _ = t.Exception, CancellationToken.None, TaskContinuationOptions.OnlyOnFaulted | TaskContinuationOptions.ExecuteSynchronously, TaskScheduler.Default);
    }

    /// <summary>
    /// Waits for the wait under way to end, then dispatches what is held, in order, each through
    /// <paramref name="dispatch"/> as a message just read; one that backs a receiver up again
    /// starts a new wait, and what follows it stays held.
    /// </summary>
    public async ValueTask ReleaseAsync(Action<ReadOnlyMemory<byte>> dispatch, CancellationToken cancellationToken)
    {
        if (pending is { } waiting)
        {
            await waiting.ConfigureAwait(false);
            pending = null;
        }

        while (pending is null && held.TryDequeue(out byte[]? message))
        {
            heldBytes -= message.Length;
            using (BeginDispatch())
            {
                dispatch(message);
            }

            StartWaitIfDue(cancellationToken);
        }
    }

    /// <summary>Whether this sender's last message backed up a receiver, so that <see cref="WaitForReceiversAsync"/> is due.</summary>
    public bool MustWait => backedUp.Count > 0;

    /// <summary>
    /// Marks this sender's message as being dispatched on this thread until the scope is
    /// disposed, so what the dispatch queues for others paces this sender.
    /// </summary>
    public DispatchScope BeginDispatch()
    {
        dispatching = this;
        return default;
    }

    /// <summary>
    /// Called after queuing for receiver <paramref name="receiverNumber"/>: when that took its
    /// <paramref name="queue"/> past the high-water mark, the sender being dispatched (if any)
    /// waits for room before it reads its next message.
    /// </summary>
    public static void Queued(long receiverNumber, SendQueue queue)
    {
        if (dispatching is { } sender && sender.wait > TimeSpan.Zero && !sender.backedUp.Contains(new Receiver(receiverNumber, queue)) && queue.NeedsRoom)
        {
            sender.backedUp.Add(new Receiver(receiverNumber, queue));
        }
    }

    /// <summary>
    /// Waits for every receiver this sender's last message backed up, all at once, so a stalled
    /// one does not use up the time of one that reads. A queue that does not come down in time
    /// is given up on (see <see cref="SendQueue"/>): what comes for it meanwhile is dropped by its
    /// subscriptions' <c>queue_length</c> as before, and nobody waits for it again until it has
    /// come down.
    /// </summary>
    public ValueTask WaitForReceiversAsync(CancellationToken cancellationToken)
    {
        // Taken before anything is awaited: the read loop goes on dispatching (and noting
        // receivers) while a wait for publishes is under way.
        Receiver[] receivers = backedUp.ToArray();
        backedUp.Clear();
        return WaitForAllAsync(receivers, cancellationToken);
    }

    /// <summary>
    /// Whether the message in <paramref name="utf8Json"/> is dispatched even while a wait is under
    /// way: a service call or response, an action goal or result, a cancel. Those carry one
    /// exchange each, not a stream, and holding them behind a flood of publishes would time out the
    /// exchange. Anything else, or a message whose op cannot be read, waits, as every message did.
    /// </summary>
    public static bool PassesPacing(ReadOnlySpan<byte> utf8Json)
    {
        try
        {
            var reader = new Utf8JsonReader(utf8Json);
            if (!reader.Read() || reader.TokenType != JsonTokenType.StartObject)
            {
                return false;
            }

            while (reader.Read() && reader.TokenType == JsonTokenType.PropertyName)
            {
                if (!reader.ValueTextEquals("op"u8))
                {
                    reader.Read();
                    reader.Skip();
                    continue;
                }

                if (!reader.Read() || reader.TokenType != JsonTokenType.String)
                {
                    return false;
                }

                foreach (byte[] op in PassingOps)
                {
                    if (reader.ValueTextEquals(op))
                    {
                        return true;
                    }
                }

                return false;
            }
        }
        catch (JsonException)
        {
            // The dispatcher refuses it as it does today; it just does not overtake the wait.
        }

        return false;
    }

    private async ValueTask WaitForAllAsync(Receiver[] receivers, CancellationToken cancellationToken)
    {
        if (receivers.Length == 1)
        {
            await WaitForRoomAsync(receivers[0], cancellationToken).ConfigureAwait(false);
            return;
        }

        var waits = new Task[receivers.Length];
        for (int i = 0; i < waits.Length; i++)
        {
            waits[i] = WaitForRoomAsync(receivers[i], cancellationToken).AsTask();
        }

        await Task.WhenAll(waits).ConfigureAwait(false);
    }

    private async ValueTask WaitForRoomAsync(Receiver receiver, CancellationToken cancellationToken)
    {
        if (!await receiver.Queue.WaitForRoomAsync(wait, clock, cancellationToken).ConfigureAwait(false))
        {
            logger.LogDebug("Client {Number}: stopped waiting for client {Receiver}'s send queue after {Wait}; it is not keeping up.", number, receiver.Number, wait);
        }
    }

    /// <summary>Ends what <see cref="BeginDispatch"/> began: nothing queued on this thread paces a sender any more.</summary>
    public readonly struct DispatchScope : IDisposable
    {
        /// <inheritdoc />
        public void Dispose() => dispatching = null;
    }

    private readonly record struct Receiver(long Number, SendQueue Queue);
}

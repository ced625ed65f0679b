namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;

/// <summary>
/// Backpressure on one client as a sender: when a message it sent took other clients' send
/// queues past their high-water mark, its read loop waits — reading nothing more, so TCP slows
/// the client's sending — until their writers have taken them down to their low-water mark, for
/// at most <see cref="RosBridgeServerOptions.SendQueueWait"/>.
/// </summary>
/// <remarks>
/// Needs no lock: the receivers are noted while the sender's message is dispatched, which is
/// synchronous on its read loop, and waited for by that same loop after the dispatch.
/// </remarks>
internal sealed class SenderPacing
{
    // The sender whose message is being dispatched on this thread: dispatch is synchronous, so
    // whatever it queues for others (a publish, a call, a goal) is queued by that sender.
    [ThreadStatic]
    private static SenderPacing? dispatching;

    private readonly long number;
    private readonly TimeSpan wait;
    private readonly TimeProvider clock;
    private readonly ILogger logger;

    // The receivers whose send queues passed their high-water mark with what this sender's last
    // message queued for them; touched only by this sender's read loop.
    private readonly List<Receiver> backedUp = new();

    /// <summary>Pacing for client <paramref name="number"/>, which waits for at most <paramref name="wait"/> (zero: never).</summary>
    public SenderPacing(long number, TimeSpan wait, TimeProvider clock, ILogger logger)
    {
        this.number = number;
        this.wait = wait;
        this.clock = clock;
        this.logger = logger;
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
    public async ValueTask WaitForReceiversAsync(CancellationToken cancellationToken)
    {
        try
        {
            if (backedUp.Count == 1)
            {
                await WaitForRoomAsync(backedUp[0], cancellationToken).ConfigureAwait(false);
                return;
            }

            var waits = new Task[backedUp.Count];
            for (int i = 0; i < waits.Length; i++)
            {
                waits[i] = WaitForRoomAsync(backedUp[i], cancellationToken).AsTask();
            }

            await Task.WhenAll(waits).ConfigureAwait(false);
        }
        finally
        {
            backedUp.Clear();
        }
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

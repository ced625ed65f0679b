namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using RosSharp.Bridge.Compression;

/// <summary>
/// Everything one client subscribed to on one topic. However many <c>subscribe</c>s a client
/// makes to a topic, it gets each message once, as rosbridge does; like rosbridge, the client's
/// subscriptions share the smallest <c>throttle_rate</c> and the smallest <c>queue_length</c>
/// (rosbridge_library's subscribe.py takes the minimum of both),
/// and the strongest <c>compression</c> (see <see cref="TopicCompression"/>). As rosbridge's
/// queue handler does, a <c>queue_length</c> of N ≥ 1 applies whatever the <c>throttle_rate</c>:
/// while the client's send queue is backed up, its newest N messages on this topic wait and
/// older ones are dropped (see <see cref="SendQueue"/>); with a <c>throttle_rate</c> they also
/// wait out the interval in <see cref="MessageThrottle"/>.
/// </summary>
/// <remarks>Used only under <see cref="TopicRouter"/>'s lock.</remarks>
internal sealed class TopicSubscriber : IDisposable
{
    // A subscribe without an id is kept under the empty key, as rosbridge keeps it under None.
    private readonly Dictionary<string, (int ThrottleRate, int QueueLength, TopicCompression Compression)> subscriptions = new(StringComparer.Ordinal);
    private readonly SendQueue.Lane lane = new();
    private MessageThrottle? throttle;

    public TopicSubscriber(BridgeConnection client)
    {
        Client = client;
    }

    public BridgeConnection Client { get; }

    public bool IsEmpty => subscriptions.Count == 0;

    /// <summary>The compression every message to this client on this topic gets.</summary>
    public TopicCompression Compression { get; private set; }

    public void Add(string? id, int throttleRate, int queueLength, TopicCompression compression)
    {
        subscriptions[id ?? ""] = (throttleRate, queueLength, compression);
        Reconfigure();
    }

    /// <summary>Removes one subscription, or all of them when <paramref name="id"/> is <c>null</c>; <c>false</c> if there was none such.</summary>
    public bool Remove(string? id)
    {
        bool removed;
        if (id is null)
        {
            removed = subscriptions.Count > 0;
            subscriptions.Clear();
        }
        else
        {
            removed = subscriptions.Remove(id);
        }

        Reconfigure();
        return removed;
    }

    /// <summary>Sends one publish; <paramref name="mayDrop"/> <c>false</c> keeps it even when the client lags (see <see cref="TopicRouter"/>).</summary>
    public void Deliver(OutgoingPublish message, bool mayDrop = true)
    {
        byte[]? publish = message.For(Compression, out string? error);
        if (publish is null)
        {
            // Never a frame the client would misread: it learns why instead.
            Client.SendStatus(StatusLevel.Error, $"publish: cannot send this message with compression {Compression.Name()}: {error}.", null);
            return;
        }

        if (!mayDrop)
        {
            Client.SendKept(publish);
        }
        else if (throttle is null)
        {
            Client.SendDroppable(publish, lane);
        }
        else
        {
            throttle.Offer(publish);
        }
    }

    public void Dispose()
    {
        throttle?.Dispose();
        throttle = null;
    }

    private void Reconfigure()
    {
        int rate = subscriptions.Count == 0 ? 0 : subscriptions.Values.Min(s => s.ThrottleRate);
        int queue = subscriptions.Count == 0 ? 0 : subscriptions.Values.Min(s => s.QueueLength);
        Compression = subscriptions.Count == 0 ? TopicCompression.None : subscriptions.Values.Max(s => s.Compression);
        lane.QueueLength = queue;
        if (throttle is not null && throttle.ThrottleRate == rate && throttle.QueueLength == queue)
        {
            return;
        }

        throttle?.Dispose();
        // Without a throttle rate, messages go straight to the client's send queue.
        throttle = rate > 0 ? new MessageThrottle(Client, lane, rate, queue) : null;
    }
}

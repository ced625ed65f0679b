namespace RosSharp.RosBridgeClient;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

// Topics: advertise, publish, unadvertise, subscribe, unsubscribe.
public sealed partial class RosSocket
{
    private readonly TopicRegistry topics = new();

    /// <summary>Announces that this socket publishes <typeparamref name="T"/> on <paramref name="topic"/>.</summary>
    /// <param name="topic">The topic.</param>
    /// <param name="latch">Whether the bridge keeps the last message for late subscribers.</param>
    /// <param name="queueSize">
    /// The queue of the ROS publisher the bridge creates; <c>null</c> sends none, and the bridge
    /// uses its own (100 in rosbridge_server). A small queue loses messages published in a burst.
    /// </param>
    /// <returns>The publication id that <see cref="Publish"/> and <see cref="Unadvertise"/> take.</returns>
    public string Advertise<T>(string topic, bool latch = false, int? queueSize = null)
        where T : Message =>
        Advertise(topic, Message.GetRosMessageName<T>(), latch, queueSize);

    /// <summary>Announces that this socket publishes messages of the ROS type <paramref name="type"/> on <paramref name="topic"/>.</summary>
    /// <param name="topic">The topic.</param>
    /// <param name="type">The ROS message type name.</param>
    /// <param name="latch">Whether the bridge keeps the last message for late subscribers.</param>
    /// <param name="queueSize">As for <see cref="Advertise{T}(string, bool, int?)"/>: <c>null</c> leaves it to the bridge.</param>
    /// <returns>The publication id that <see cref="Publish"/> and <see cref="Unadvertise"/> take.</returns>
    public string Advertise(string topic, string type, bool latch = false, int? queueSize = null)
    {
        RequireName(topic, nameof(topic));
        RequireName(type, nameof(type));
        string id = NextId("advertise", topic);
        topics.AddPublisher(id, new TopicPublisher(topic, type));
        Announce(id, new Advertisement { id = id, topic = topic, type = type, latch = latch ? true : null, queue_size = queueSize });
        return id;
    }

    /// <summary>How many plain <see cref="Publish"/> messages were dropped, since this socket was made, because its outgoing queue was full (see <see cref="RosSocketOptions.PublishWaitWhenFull"/>).</summary>
    public long DroppedPublishes => outgoing.Dropped;

    /// <summary>The bytes of the publishes waiting now to be written, bounded by <see cref="RosSocketOptions.MaxQueuedPublishBytes"/>.</summary>
    public long QueuedPublishBytes => outgoing.QueuedBytes;

    /// <summary>How many plain <see cref="Publish"/> calls are blocked now, waiting for room in the queue.</summary>
    internal int PublishersWaiting => outgoing.Blocked;

    /// <summary>
    /// Publishes <paramref name="message"/> under an advertisement made with <see cref="Advertise{T}"/>,
    /// without ever growing the outgoing queue past <see cref="RosSocketOptions.MaxQueuedPublishBytes"/>:
    /// when it is full, this waits (blocking the caller) at most <see cref="RosSocketOptions.PublishWaitWhenFull"/>
    /// for room; if none comes, it drops the oldest plain publishes still queued to make room, counts them in
    /// <see cref="DroppedPublishes"/> and logs a rate-limited warning. Until the writer sends again, later
    /// publishes then drop at once instead of each waiting. Use <see cref="PublishAsync"/> to wait for room
    /// without blocking and without loss.
    /// </summary>
    /// <exception cref="ArgumentException">The id is not an advertisement of this socket.</exception>
    /// <exception cref="RosConnectionException">The socket is closed.</exception>
    public void Publish(string id, Message message) => PublishWaitingAtMost(id, message, options.PublishWaitWhenFull);

    /// <summary>
    /// <see cref="Publish(string, Message)"/> with its own longest wait for room: an action server
    /// publishes actionlib's status arrays and feedback with none, so its loop never blocks.
    /// </summary>
    internal void PublishWaitingAtMost(string id, Message message, TimeSpan wait) =>
        AddDroppable(Publication(id, message, out long size), size, wait);

    /// <summary>Queues <paramref name="item"/> as a plain publish: it waits at most <paramref name="wait"/> for room, then the oldest plain publishes make room, counted and warned.</summary>
    private void AddDroppable(Outgoing item, long size, TimeSpan wait)
    {
        QueueAdd added = outgoing.AddPublish(item, size, QueueLimitNow(), wait, out int dropped);
        Check(added, item);
        if (dropped > 0)
        {
            log.WarnRepeated(
                "Dropped publishes",
                $"The outgoing queue to {Uri} is full ({options.MaxQueuedPublishBytes} bytes of publishes) and the connection is not taking them; dropped {dropped} publish(es), the oldest first ({outgoing.Dropped} since the socket was made).");
        }
    }

    /// <summary>
    /// Publishes <paramref name="message"/>, waiting asynchronously for room when the outgoing queue
    /// holds <see cref="RosSocketOptions.MaxQueuedPublishBytes"/> already; it is never dropped. The task
    /// completes once the message is queued (at once when there is room), not when it is written, so
    /// awaiting each publish in a loop paces the loop to the connection with no message lost.
    /// </summary>
    /// <exception cref="ArgumentException">The id is not an advertisement of this socket.</exception>
    /// <exception cref="RosConnectionException">The socket is closed, or closes while this waits.</exception>
    /// <exception cref="OperationCanceledException"><paramref name="cancellationToken"/> was canceled before there was room; the message was not queued.</exception>
    public ValueTask PublishAsync(string id, Message message, CancellationToken cancellationToken = default)
    {
        Outgoing item = Publication(id, message, out long size);
        cancellationToken.ThrowIfCancellationRequested();
        ValueTask<QueueAdd> adding = outgoing.AddPublishAsync(item, size, QueueLimitNow(), cancellationToken);
        if (adding.IsCompletedSuccessfully)
        {
            Check(adding.Result, item);
            return default;
        }

        return AwaitRoomAsync(adding, item);
    }

    /// <summary>
    /// Publishes outside the bound, for actionlib's goals, cancels and results, which must neither be
    /// dropped nor keep their caller waiting; with <paramref name="track"/> the task completes when the
    /// message is written, otherwise at once. Reconnect's <see cref="ReconnectOptions.WhileReconnecting"/> rules still apply.
    /// </summary>
    internal Task PublishExempt(string id, Message message, bool track = true, Func<bool>? wanted = null)
    {
        TaskCompletionSource<bool>? sent = track ? new(TaskCreationOptions.RunContinuationsAsynchronously) : null;
        Outgoing item = Publication(id, message, out long size, sent, wanted);
        Check(outgoing.AddExemptPublish(item, size, QueueLimitNow()), item);
        return sent?.Task ?? Task.CompletedTask;
    }

    private async ValueTask AwaitRoomAsync(ValueTask<QueueAdd> adding, Outgoing item) => Check(await adding.ConfigureAwait(false), item);

    /// <summary>The wire form of a publish; errors in the arguments or the message surface here, at the caller.</summary>
    private Outgoing Publication(string id, Message message, out long size, TaskCompletionSource<bool>? sent = null, Func<bool>? wanted = null)
    {
        if (message is null)
        {
            throw new ArgumentNullException(nameof(message));
        }

        if (!topics.TryGetPublisher(id, out TopicPublisher? publisher))
        {
            throw new ArgumentException($"'{id}' is not an advertisement of this socket; call Advertise first.", nameof(id));
        }

        // The advertisement id is this socket's handle; on the wire each message gets its own
        // id, so a bridge's status about one publish names that publish (docs/rosbridge-protocol.md, Envelope).
        var publication = new Publication { id = NextId("publish", publisher.Topic), topic = publisher.Topic, msg = message };
        return Counted(publication, out size, sent, wanted);
    }

    /// <summary>An envelope that counts against <see cref="RosSocketOptions.MaxQueuedPublishBytes"/>, in a pooled buffer where the serializer allows.</summary>
    private Outgoing Counted(object envelope, out long size, TaskCompletionSource<bool>? sent = null, Func<bool>? wanted = null)
    {
        if (pooledPublishes)
        {
            (byte[] rented, int length) = serializer is NewtonsoftSerializer newtonsoft
                ? NewtonsoftSerializer.SerializePooled(envelope, newtonsoft.NonFiniteAsNull)
                : MicrosoftSerializer.SerializePooled(envelope, ((MicrosoftSerializer)serializer).NonFiniteAsNull);
            // What the queue holds is the whole rented array, so that is what counts against its bound.
            size = rented.Length;
            return new Outgoing(rented, sent, wanted, length);
        }

        byte[] bytes = serializer.Serialize(envelope);
        size = bytes.Length;
        return new Outgoing(bytes, sent, wanted);
    }

    /// <summary>
    /// While reconnecting, the most publishes that may wait for the new connection
    /// (<see cref="ReconnectOptions.MaxQueuedPublishes"/>); <c>null</c> otherwise.
    /// </summary>
    /// <exception cref="RosConnectionException">The socket is reconnecting and refuses publishes meanwhile.</exception>
    private int? QueueLimitNow()
    {
        if (State != RosSocketState.Reconnecting)
        {
            return null;
        }

        ReconnectOptions policy = options.Reconnect;
        if (policy.WhileReconnecting == PublishWhileReconnecting.Refuse)
        {
            throw new RosConnectionException(Uri, "the connection was lost and the socket is reconnecting");
        }

        return policy.MaxQueuedPublishes;
    }

    /// <summary>Throws when <paramref name="item"/> was refused, after giving back its bytes.</summary>
    private void Check(QueueAdd added, Outgoing item)
    {
        if (added is QueueAdd.Closed or QueueAdd.CountFull)
        {
            item.Release();
        }

        switch (added)
        {
            case QueueAdd.Closed:
                throw Closed();
            case QueueAdd.CountFull:
                throw new RosSendQueueFullException(options.Reconnect.MaxQueuedPublishes);
        }
    }

    /// <summary>Withdraws an advertisement.</summary>
    public void Unadvertise(string id)
    {
        if (topics.TryRemovePublisher(id, out TopicPublisher? publisher))
        {
            Withdraw(id);
            // rosbridge_server removes only the advertisement whose id this names: any other id
            // would leave the ROS publisher in place.
            _ = Send(new Unadvertisement { id = id, topic = publisher.Topic }, track: false);
        }
    }

    /// <summary>
    /// Subscribes to <paramref name="topic"/>. <paramref name="handler"/> receives each message in
    /// order, on its own queue, never on the receive loop; if it throws, the error is logged and
    /// delivery goes on. It gets only messages: a <c>publish</c> whose <c>msg</c> is missing,
    /// <c>null</c>, not an object or does not fit <typeparamref name="T"/> is logged (naming the
    /// subscription, topic and why) and skipped.
    /// </summary>
    /// <param name="topic">The topic.</param>
    /// <param name="handler">Receives each message, in order, off the receive loop.</param>
    /// <param name="throttle_rate">The least time between two messages, in milliseconds (0: no limit).</param>
    /// <param name="queue_length">
    /// How many messages the bridge holds for this subscription when they come faster than it
    /// sends; older ones are dropped. 0 (the default) keeps them all.
    /// </param>
    /// <param name="fragment_size">The largest message the bridge should send whole.</param>
    /// <param name="compression"><c>none</c>, <c>png</c> or <c>cbor</c>: how the bridge encodes the messages, as for the overload that names the type; for <c>cbor-raw</c> use that overload, since <see cref="SerializedMessage"/> stands for any type.</param>
    /// <param name="ensureThreadSafety">
    /// ROS#'s switch to run the handler under a lock, so two receive threads never run it at
    /// once. Here it changes nothing: each subscription's handler always runs on its own serial
    /// queue, one message at a time. Accepted so ROS# calls compile.
    /// </param>
    /// <returns>The subscription id that <see cref="Unsubscribe"/> takes.</returns>
    public string Subscribe<T>(string topic, SubscriptionHandler<T> handler, int throttle_rate = 0, int queue_length = 0, int fragment_size = int.MaxValue, string compression = "none", bool ensureThreadSafety = false)
        where T : Message =>
        Subscribe(topic, Message.GetRosMessageName<T>(), handler, throttle_rate, queue_length, fragment_size, compression);

    /// <summary>
    /// Subscribes to <paramref name="topic"/>, naming the ROS type explicitly (for generic message
    /// classes that declare no <c>RosMessageName</c>). Delivery is as for <see cref="Subscribe{T}(string, SubscriptionHandler{T}, int, int, int, string, bool)"/>.
    /// </summary>
    /// <param name="topic">The topic.</param>
    /// <param name="type">The ROS message type name.</param>
    /// <param name="handler">Receives each message, in order, off the receive loop.</param>
    /// <param name="throttle_rate">The least time between two messages, in milliseconds (0: no limit).</param>
    /// <param name="queue_length">How many messages the bridge holds when they come faster than it sends; older ones are dropped. 0 (the default) keeps them all.</param>
    /// <param name="fragment_size">The largest message the bridge should send whole.</param>
    /// <param name="compression">
    /// How the bridge encodes the messages: <c>none</c> (JSON text), <c>png</c> (the JSON packed
    /// into a PNG), <c>cbor</c> (a binary CBOR frame; <c>uint8[]</c> and numeric arrays travel as
    /// raw bytes, the cheapest form for images and point clouds) or <c>cbor-raw</c> (the
    /// ROS-serialized bytes; then <typeparamref name="T"/> must be <see cref="SerializedMessage"/>).
    /// The handler gets the same message whichever of the first three is used.
    /// </param>
    /// <returns>The subscription id that <see cref="Unsubscribe"/> takes.</returns>
    public string Subscribe<T>(string topic, string type, SubscriptionHandler<T> handler, int throttle_rate = 0, int queue_length = 0, int fragment_size = int.MaxValue, string compression = "none")
        where T : Message =>
        Subscribe(topic, type, handler, queue: null, throttle_rate, queue_length, fragment_size, compression);

    /// <summary>
    /// As the public <c>Subscribe</c>, with the handler on <paramref name="queue"/>: subscriptions
    /// that share a queue see their messages in the order they arrived on the connection, across
    /// topics — actionlib's status, feedback and result, or goal and cancel, must not overtake one
    /// another. For the action engines, which own their queues.
    /// </summary>
    internal string Subscribe<T>(string topic, string type, SubscriptionHandler<T> handler, SerialQueue? queue, int throttle_rate = 0, int queue_length = 0, int fragment_size = int.MaxValue, string compression = "none")
        where T : Message
    {
        RequireName(topic, nameof(topic));
        RequireName(type, nameof(type));
        if (handler is null)
        {
            throw new ArgumentNullException(nameof(handler));
        }

        compression ??= "none";
        if (!IsCompression(compression))
        {
            throw new NotSupportedException($"Compression '{compression}' is not one rosbridge knows; use none, png, cbor or cbor-raw.");
        }

        bool raw = compression == "cbor-raw";
        if (raw != (typeof(T) == typeof(SerializedMessage)))
        {
            throw new ArgumentException(
                raw
                    ? $"With compression cbor-raw the bridge sends the serialized bytes, not a {typeof(T).Name}; subscribe with SerializedMessage."
                    : "A SerializedMessage comes only with compression cbor-raw.",
                nameof(compression));
        }

        string id = NextId("subscribe", topic);
        queue ??= new SerialQueue(log, $"subscription {id}");
        var subscriber = new TopicSubscriber(id, topic, raw, payload =>
        {
            // Held from the receive loop until decoded, not through the handler: what it gets
            // owns its data. One closure per message, as without holds: a few more small objects
            // per message would cost about what the document's pooling saves.
            payload.Retain();
            queue.Post(() =>
            {
                T? decoded;
                try
                {
                    // Checked when the handler would run, so nothing arrives after Unsubscribe returns.
                    decoded = topics.IsSubscribed(id) ? Decode<T>(payload, id, topic) : null;
                }
                finally
                {
                    payload.Release();
                }

                if (decoded is not null)
                {
                    handler(decoded);
                }
            });
        });
        topics.AddSubscriber(subscriber);

        Announce(
            id,
            new Subscription
            {
                id = id,
                topic = topic,
                type = type,
                throttle_rate = throttle_rate,
                queue_length = queue_length,
                fragment_size = fragment_size == int.MaxValue ? null : fragment_size,
                compression = compression,
            });
        return id;
    }

    /// <summary>Ends a subscription; messages already queued for it are not delivered.</summary>
    public void Unsubscribe(string id)
    {
        if (topics.RemoveSubscriber(id) is not { } subscriber)
        {
            return;
        }

        Withdraw(subscriber.Id);
        _ = Send(new Unsubscription { id = id, topic = subscriber.Topic }, track: false);
    }

    private static void RequireName(string name, string parameter)
    {
        if (string.IsNullOrWhiteSpace(name))
        {
            throw new ArgumentException("A name is required.", parameter);
        }
    }

    /// <summary>
    /// The message in <paramref name="payload"/>, or <c>null</c> (logged, naming the subscription,
    /// topic and why) when it is no message of <typeparamref name="T"/>: a handler gets only
    /// messages. <c>{}</c> is one, of defaults, as rosbridge fills a message's missing fields.
    /// </summary>
    private T? Decode<T>(MessagePayload payload, string id, string topic)
        where T : Message
    {
        if (payload.Kind != FieldKind.Object)
        {
            log.WarnRepeated("Skipped a publish whose msg is not an object", $"Skipped a message on {topic} for subscription {id}: its 'msg' is JSON {payload.Kind}, not an object; the handler was not called.");
            return null;
        }

        try
        {
            return payload.Deserialize<T>();
        }
        catch (RosSerializationException e)
        {
            log.WarnRepeated("Skipped a publish whose msg does not fit", $"Skipped a message on {topic} for subscription {id}: {e.Message.TrimEnd('.')}; the handler was not called.");
            return null;
        }
    }

    private static bool IsCompression(string compression) => compression is "none" or "png" or "cbor" or "cbor-raw";
}
